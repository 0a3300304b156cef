/* vbix: dispatch to the subcommands. */
#include <fcntl.h>
#include <locale.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "tui.h" /* cmd_tui, the explorer */

/* A closed standard descriptor would be reused by the next open() (a CSV
 * file would receive what is printed to stdout): hold 0, 1 and 2 with
 * /dev/null opened read-only, so writes to a closed stdout fail (EBADF)
 * and are reported rather than lost. */
static void hold_std_fds(void)
{
	for (int fd = 0; fd <= 2; fd++)
		if (fcntl(fd, F_GETFD) < 0) {
			int n = open("/dev/null", O_RDONLY);
			if (n >= 0 && n != fd) {
				dup2(n, fd);
				close(n);
			}
		}
}

static int dispatch(int argc, char **argv);

int main(int argc, char **argv)
{
	hold_std_fds();
	setlocale(LC_ALL, "");
	setlocale(LC_NUMERIC, "C");
	int explorer = argc < 2 || !strcmp(argv[1], "tui");
	if (!explorer && outfile_wrap_stdout()) {
		fprintf(stderr, "vbix: out of memory\n");
		return VBIX_EXIT_NUMERIC;
	}
	return cli_finish_stdout(dispatch(argc, argv));
}

/* Runs the command argv[1] with the arguments after it. */
static int dispatch(int argc, char **argv)
{
	if (argc < 2) {
		if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO))
			return cmd_tui(0, argv + 1);
		cli_usage(stderr);
		fprintf(stderr, "vbix: no terminal: give a command (e.g. vbix run pakrashi --json)\n");
		return VBIX_EXIT_USAGE;
	}
	const char *cmd = argv[1];
	int sub_argc = argc - 2;
	char **sub_argv = argv + 2;

	if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
		cli_usage(stdout);
		return VBIX_EXIT_OK;
	}
	if (!strcmp(cmd, "--version")) {
		printf("vbix %s\n", VBIX_VERSION);
		return VBIX_EXIT_OK;
	}
	static const struct {
		const char *name;
		int (*fn)(int, char **);
	} commands[] = {
		{"modes", cmd_modes}, {"tune", cmd_tune},     {"run", cmd_run},     {"sweep", cmd_sweep},
		{"stats", cmd_stats}, {"params", cmd_params}, {"plot", cmd_plot},   {"script", cmd_script},
		{"tui", cmd_tui},     {"road", cmd_road},     {"merge", cmd_merge},
		{"driveby", cmd_driveby}, {"frf", cmd_frf},
		{"design", cmd_design},
	};
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		if (!strcmp(cmd, commands[i].name))
			return commands[i].fn(sub_argc, sub_argv);
	/* `#!/usr/bin/env vbix` scripts: vbix FILE.lua ARGS... */
	size_t len = strlen(cmd);
	if (len > 4 && !strcmp(cmd + len - 4, ".lua"))
		return cmd_script(argc - 1, argv + 1);
	fprintf(stderr, "vbix: unknown command '%s' (try vbix --help)\n", cmd);
	return VBIX_EXIT_USAGE;
}
