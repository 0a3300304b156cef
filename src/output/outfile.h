/* A checked, atomic output file: the data goes to a temporary file in the
 * target's directory, and only a commit in which every write, the flush and
 * the close succeeded renames it over the target. A failed or aborted file
 * leaves the target as it was and no temporary behind.
 *
 *     outfile o;
 *     if (outfile_open(&o, path, &err)) ...           err names the file
 *     fprintf(o.f, ...);                               unchecked here
 *     if (outfile_commit(&o, &err)) ...               checked here (ferror)
 *
 * "-" is standard output: written directly (no temporary), commit flushes it
 * and checks ferror(stdout); it is not closed (main closes stdout). The names
 * /dev/stdout, /dev/fd/1 and /proc/self/fd/1 are treated as "-".
 * /dev/null is written directly too (no temporary; nothing to lose).
 * An existing target that is not a regular file (a FIFO, another device, a
 * directory) is refused. A symbolic link to a regular file is followed: the
 * file it points to is replaced, the link kept. */
#ifndef VBIX_OUTFILE_H
#define VBIX_OUTFILE_H

#include <stdio.h>

#include "vbix.h"

typedef struct {
	FILE *f;       /* write here between open and commit/abort */
	char *name;    /* the final name as given (for messages); "-" for stdout */
	char *target;  /* the file renamed over (symlinks resolved); NULL = direct */
	char *tmp;     /* the temporary name; NULL when written directly */
	int is_stdout; /* f is stdout */
	void *sink;    /* private: the descriptor under f and its first error */
} outfile;

/* Opens path for writing (see above). Returns 0, or on failure an errno
 * value (> 0) with err naming the file and the reason (err->code is
 * VBIX_EINPUT), and o->f is NULL. */
int outfile_open(outfile *o, const char *path, vbix_error *err);

/* As outfile_open, for a file another program writes (gnuplot): creates the
 * empty temporary o->tmp (keeping the target's extension; o->f stays NULL)
 * for it to fill; commit renames it over the target, abort removes it.
 * Standard output and /dev/null are refused. */
int outfile_reserve(outfile *o, const char *path, vbix_error *err);

/* Opens path to be written in place as the data comes, without a
 * temporary, for output that must survive the program being killed (sweep
 * shards): keep < 0 creates or empties the file (any writable file: a FIFO
 * or a device too; "-" and the other names of stdout are standard output);
 * keep >= 0 opens an existing regular file, cuts it to keep bytes and
 * appends. Returns 0 or an errno with err naming the file. Writes go
 * through a 64 KiB buffer, so a line flushed with outfile_flush reaches
 * the file in one write. outfile_commit closes it (checked); abort closes
 * it and leaves what was written. */
int outfile_open_inplace(outfile *o, const char *path, long long keep, vbix_error *err);

/* Flushes o->f and checks it: 0, or the errno of its first failed write
 * (with err naming the file). */
int outfile_flush(outfile *o, vbix_error *err);

/* Flushes, checks every earlier write (ferror), closes and renames the
 * temporary over the target. Returns 0, or on failure removes the temporary
 * and returns the errno (> 0; EPIPE for a closed pipe) with err naming the
 * final file and the reason (strerror). Frees o's names either way. */
int outfile_commit(outfile *o, vbix_error *err);

/* Closes and removes the temporary (the target is untouched); frees o's
 * names. Safe after a failed open and after commit. */
void outfile_abort(outfile *o);

/* The name to use in messages: "standard output" for "-" (and the other
 * names of stdout), else the name. */
const char *outfile_label(const char *name);

/* Checks stream f after writing (fflush and ferror): 0, or the errno of the
 * failure (the first one on stdout once wrapped; EIO if none was recorded).
 * For the text written to stdout. */
int outfile_check_stream(FILE *f);

/* Replaces stdout by a stream over descriptor 1 that remembers the errno of
 * its first failed write, so outfile_check_stream(stdout) can name the
 * reason. Line buffered on a terminal, fully buffered otherwise. Call once,
 * before anything is written; not for curses programs. 0 or ENOMEM. */
int outfile_wrap_stdout(void);

#endif
