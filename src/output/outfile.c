/* The checked, atomic output file (see outfile.h). Files are written through
 * a stdio cookie stream over the temporary's descriptor so that the errno of
 * the first failed write is kept for the message, whatever happens to errno
 * later. */
#define _GNU_SOURCE
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The descriptor under a cookie stream and the first error seen on it. */
typedef struct {
	int fd;
	int error;
} sink_fd;

static ssize_t sink_write(void *cookie, const char *buf, size_t n)
{
	sink_fd *s = cookie;
	size_t done = 0;
	while (done < n) {
		ssize_t w = write(s->fd, buf + done, n - done);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0) {
			if (!s->error)
				s->error = w < 0 ? errno : ENOSPC;
			return done > 0 ? (ssize_t)done : -1;
		}
		done += (size_t)w;
	}
	return (ssize_t)done;
}

static int sink_close(void *cookie)
{
	sink_fd *s = cookie;
	int rc = close(s->fd);
	if (rc != 0 && !s->error)
		s->error = errno;
	return rc;
}

static FILE *sink_open(int fd, void **out)
{
	sink_fd *s = malloc(sizeof *s);
	if (!s)
		return NULL;
	s->fd = fd;
	s->error = 0;
	cookie_io_functions_t io = {.read = NULL, .write = sink_write, .seek = NULL, .close = sink_close};
	FILE *f = fopencookie(s, "w", io);
	if (!f) {
		free(s);
		return NULL;
	}
	*out = s;
	return f;
}

static int is_stdout_name(const char *p)
{
	return !strcmp(p, "-") || !strcmp(p, "/dev/stdout") || !strcmp(p, "/dev/fd/1") ||
	       !strcmp(p, "/proc/self/fd/1");
}

const char *outfile_label(const char *name)
{
	return !name || is_stdout_name(name) ? "standard output" : name;
}

static int fail(vbix_error *err, const char *name, int e, const char *why)
{
	vbix_fail(err, VBIX_EINPUT, "cannot write %s: %s", outfile_label(name), why ? why : strerror(e));
	return e;
}

static const char *kind_of(mode_t m)
{
	if (S_ISDIR(m))
		return "a directory, not a regular file";
	if (S_ISFIFO(m))
		return "a FIFO, not a regular file";
	if (S_ISCHR(m) || S_ISBLK(m))
		return "a device, not a regular file";
	if (S_ISSOCK(m))
		return "a socket, not a regular file";
	return "not a regular file";
}

static void clear(outfile *o)
{
	free(o->name);
	free(o->target);
	free(o->tmp);
	memset(o, 0, sizeof *o);
}

/* The extension of base (".png") when it is short and plain, else "". */
static const char *plain_extension(const char *base)
{
	const char *dot = strrchr(base, '.');
	if (!dot || dot == base || strlen(dot) > 9)
		return "";
	for (const char *p = dot + 1; *p; p++)
		if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9')))
			return "";
	return dot;
}

/* Opens a fresh temporary beside target (O_EXCL, mode 0666 less the umask,
 * like fopen would), named .vbix-PID-TAG.tmp plus the target's extension
 * (so a program choosing a format by extension sees the right one, and no
 * character of the user's name reaches it); returns the descriptor and sets
 * *tmp, or -1. */
static int open_temporary(const char *target, char **tmp)
{
	static atomic_uint counter;
	const char *slash = strrchr(target, '/');
	size_t dirlen = slash ? (size_t)(slash - target) + 1 : 0;
	const char *ext = plain_extension(slash ? slash + 1 : target);
	size_t len = dirlen + 64;
	char *name = malloc(len);
	if (!name) {
		errno = ENOMEM;
		return -1;
	}
	for (int attempt = 0; attempt < 100; attempt++) {
		struct timespec ts;
		clock_gettime(CLOCK_REALTIME, &ts);
		unsigned tag = (unsigned)ts.tv_nsec ^ (atomic_fetch_add(&counter, 1) * 2654435761u);
		snprintf(name, len, "%.*s.vbix-%ld-%08x.tmp%s", (int)dirlen, target, (long)getpid(), tag, ext);
		int fd = open(name, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
		if (fd >= 0) {
			*tmp = name;
			return fd;
		}
		if (errno != EEXIST)
			break;
	}
	int e = errno;
	free(name);
	errno = e;
	return -1;
}

/* Opens a file written in place, without a temporary (/dev/null). */
static int open_direct(outfile *o, const char *path, vbix_error *err)
{
	int fd = open(path, O_WRONLY | O_CLOEXEC);
	if (fd < 0)
		return fail(err, path, errno, NULL);
	o->f = sink_open(fd, &o->sink);
	if (!o->f) {
		close(fd);
		return fail(err, path, ENOMEM, NULL);
	}
	return 0;
}

/* Checks the target, resolves a symbolic link and creates the temporary;
 * returns its descriptor (o->target, o->tmp set) or -errno with err set. */
static int make_temporary(outfile *o, const char *path, vbix_error *err)
{
	struct stat st;
	int exists = stat(path, &st) == 0;
	if (!exists && errno != ENOENT) {
		int e = fail(err, path, errno, NULL);
		clear(o);
		return -e;
	}
	if (exists && !S_ISREG(st.st_mode)) {
		int e = fail(err, path, ENOTSUP, kind_of(st.st_mode));
		clear(o);
		return -e;
	}
	struct stat lst;
	if (exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
		o->target = realpath(path, NULL); /* replace the file, keep the link */
	else
		o->target = strdup(path);
	int fd = o->target ? open_temporary(o->target, &o->tmp) : (errno = ENOMEM, -1);
	if (fd < 0) {
		int e = fail(err, path, errno, NULL);
		clear(o);
		return -e;
	}
	if (exists)
		(void)fchmod(fd, st.st_mode & 07777);
	return fd;
}

int outfile_open(outfile *o, const char *path, vbix_error *err)
{
	memset(o, 0, sizeof *o);
	o->name = strdup(path);
	if (!o->name)
		return fail(err, path, ENOMEM, NULL);
	if (is_stdout_name(path)) {
		o->f = stdout;
		o->is_stdout = 1;
		return 0;
	}
	if (!strcmp(path, "/dev/null")) {
		int e = open_direct(o, path, err);
		if (e)
			clear(o);
		return e;
	}
	int fd = make_temporary(o, path, err);
	if (fd < 0)
		return -fd;
	o->f = sink_open(fd, &o->sink);
	if (!o->f) {
		close(fd);
		unlink(o->tmp);
		int e = fail(err, path, ENOMEM, NULL);
		clear(o);
		return e;
	}
	return 0;
}

int outfile_reserve(outfile *o, const char *path, vbix_error *err)
{
	memset(o, 0, sizeof *o);
	o->name = strdup(path);
	if (!o->name)
		return fail(err, path, ENOMEM, NULL);
	if (is_stdout_name(path) || !strcmp(path, "/dev/null")) {
		int e = fail(err, path, ENOTSUP, "another program writes this file: give a regular file");
		clear(o);
		return e;
	}
	int fd = make_temporary(o, path, err);
	if (fd < 0)
		return -fd;
	if (close(fd) != 0) {
		int e = fail(err, path, errno, NULL);
		unlink(o->tmp);
		clear(o);
		return e;
	}
	return 0;
}

int outfile_open_inplace(outfile *o, const char *path, long long keep, vbix_error *err)
{
	memset(o, 0, sizeof *o);
	o->name = strdup(path);
	if (!o->name)
		return fail(err, path, ENOMEM, NULL);
	if (is_stdout_name(path) && keep < 0) {
		o->f = stdout;
		o->is_stdout = 1;
		return 0;
	}
	int fd = keep < 0 ? open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)
			  : open(path, O_WRONLY | O_CLOEXEC);
	struct stat st;
	int e = 0;
	if (fd < 0)
		e = errno;
	else if (keep >= 0 && (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)))
		e = ENOTSUP;
	else if (keep >= 0 && (ftruncate(fd, (off_t)keep) != 0 || lseek(fd, 0, SEEK_END) < 0))
		e = errno;
	if (!e && !(o->f = sink_open(fd, &o->sink)))
		e = ENOMEM;
	if (e) {
		if (fd >= 0)
			close(fd);
		fail(err, path, e, e == ENOTSUP ? "not a regular file" : NULL);
		clear(o);
		return e;
	}
	setvbuf(o->f, NULL, _IOFBF, (size_t)1 << 16);
	return 0;
}

int outfile_flush(outfile *o, vbix_error *err)
{
	if (o->is_stdout) {
		int e = outfile_check_stream(stdout);
		return e ? fail(err, o->name, e, NULL) : 0;
	}
	sink_fd *s = o->sink;
	int bad = fflush(o->f) != 0 || ferror(o->f);
	int e = s && s->error ? s->error : bad ? EIO : 0;
	return e ? fail(err, o->name, e, NULL) : 0;
}

/* stdout once outfile_wrap_stdout replaced it (the first error on fd 1). */
static FILE *wrapped_stdout;
static sink_fd *stdout_sink;

int outfile_wrap_stdout(void)
{
	void *s = NULL;
	FILE *f = sink_open(STDOUT_FILENO, &s);
	if (!f)
		return ENOMEM;
	if (isatty(STDOUT_FILENO))
		setvbuf(f, NULL, _IOLBF, 0);
	fflush(stdout);
	stdout = f;
	wrapped_stdout = f;
	stdout_sink = s;
	return 0;
}

int outfile_check_stream(FILE *f)
{
	errno = 0;
	int bad = fflush(f) != 0 || ferror(f);
	int e = errno;
	if (f == wrapped_stdout && stdout_sink->error)
		return stdout_sink->error;
	return bad ? (e ? e : EIO) : 0;
}

/* Closes o's cookie stream: 0, or the first error seen on its descriptor
 * (EIO if the stream failed without one). Frees the cookie. */
static int close_checked(outfile *o)
{
	sink_fd *s = o->sink;
	int bad = fflush(o->f) != 0;
	bad |= ferror(o->f) != 0;
	bad |= fclose(o->f) != 0;
	o->f = NULL;
	int e = s->error ? s->error : bad ? EIO : 0;
	free(s);
	o->sink = NULL;
	return e;
}

int outfile_commit(outfile *o, vbix_error *err)
{
	int e = 0;
	if (!o->f && o->tmp) {
		/* reserved: another program wrote the temporary */
		if (rename(o->tmp, o->target) != 0) {
			e = fail(err, o->name, errno, NULL);
			unlink(o->tmp);
		}
	} else if (!o->f) {
		e = fail(err, o->name, EBADF, "not open");
	} else if (o->is_stdout) {
		e = outfile_check_stream(stdout);
		if (e)
			fail(err, o->name, e, NULL);
	} else {
		e = close_checked(o);
		if (e)
			fail(err, o->name, e, NULL);
		else if (o->tmp && rename(o->tmp, o->target) != 0)
			e = fail(err, o->name, errno, NULL);
		if (e && o->tmp)
			unlink(o->tmp);
	}
	o->f = NULL;
	clear(o);
	return e;
}

void outfile_abort(outfile *o)
{
	if (o->f && !o->is_stdout)
		fclose(o->f);
	free(o->sink);
	if (o->tmp)
		unlink(o->tmp);
	clear(o);
}
