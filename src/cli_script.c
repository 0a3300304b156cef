/* STUB: replaced by the Lua scripting work (issue 4). */
#include <stdio.h>

#include "cli.h"

int cmd_script(int argc, char **argv)
{
	(void)argc;
	(void)argv;
	fprintf(stderr, "vbix script: not implemented yet\n");
	return VBIX_EXIT_USAGE;
}
