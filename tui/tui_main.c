/* STUB: the curses explorer (issue 3). */
#include <stdio.h>

#include "cli.h"

int cmd_tui(int argc, char **argv)
{
	(void)argc;
	(void)argv;
	fprintf(stderr, "vbix tui: not implemented yet\n");
	return VBIX_EXIT_USAGE;
}
