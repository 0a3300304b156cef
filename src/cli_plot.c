/* STUB: replaced by the TUI/gnuplot work (issue 3). */
#include <stdio.h>

#include "cli.h"

int cmd_plot(int argc, char **argv)
{
	(void)argc;
	(void)argv;
	fprintf(stderr, "vbix plot: not implemented yet\n");
	return VBIX_EXIT_USAGE;
}
