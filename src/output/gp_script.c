/* The gnuplot script builder (see gnuplot.h): quoting, data blocks, the plot
 * commands, and the two renderings (dumb text, a file). Numbers are written
 * with '.' (the caller keeps LC_NUMERIC at "C"; vbix's main does). */
#define _GNU_SOURCE /* memmem */
#include "gp_proc.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Appends s as a gnuplot string expression: single-quoted runs (no escapes,
 * no backquote or macro substitution inside single quotes) joined by `.`
 * with "'" for each quote, because gnuplot 5.4 misreads several doubled
 * quotes in a row ('ab' fails). Newlines become blanks. */
static void buf_quoted(gp_buf *b, const char *s)
{
	gp_buf_puts(b, "'");
	for (; *s; s++) {
		if (*s == '\'')
			gp_buf_puts(b, "'.\"'\".'");
		else if (*s == '\n' || *s == '\r')
			gp_buf_puts(b, " ");
		else
			gp_buf_add(b, s, 1);
	}
	gp_buf_puts(b, "'");
}

/* Writes one series as a datablock; for the dumb terminal long series are
 * thinned to the min and max of each of `buckets` slices (peaks kept). */
static void write_block(gp_buf *b, int idx, const plot_series *s, size_t buckets)
{
	gp_buf_printf(b, "$S%d << EOD\n", idx);
	size_t stride = s->stride ? s->stride : 1;
	size_t n = s->n;
#define VAL(arr, i) ((arr)[(i)*stride])
	if (buckets == 0 || n <= 2 * buckets) {
		for (size_t i = 0; i < n; i++) {
			double x = VAL(s->x, i), y = VAL(s->y, i);
			if (isfinite(x) && isfinite(y))
				gp_buf_printf(b, "%.9g %.9g\n", x, y);
			else
				gp_buf_printf(b, "%.9g NaN\n", isfinite(x) ? x : 0.0);
		}
	} else {
		for (size_t k = 0; k < buckets; k++) {
			size_t i0 = n * k / buckets, i1 = n * (k + 1) / buckets;
			size_t imin = i0, imax = i0;
			for (size_t i = i0; i < i1; i++) {
				double y = VAL(s->y, i);
				if (!isfinite(y))
					continue;
				if (!isfinite(VAL(s->y, imin)) || y < VAL(s->y, imin))
					imin = i;
				if (!isfinite(VAL(s->y, imax)) || y > VAL(s->y, imax))
					imax = i;
			}
			size_t a = imin < imax ? imin : imax, c = imin < imax ? imax : imin;
			if (isfinite(VAL(s->y, a)))
				gp_buf_printf(b, "%.9g %.9g\n", VAL(s->x, a), VAL(s->y, a));
			if (c != a && isfinite(VAL(s->y, c)))
				gp_buf_printf(b, "%.9g %.9g\n", VAL(s->x, c), VAL(s->y, c));
		}
	}
#undef VAL
	gp_buf_puts(b, "EOD\n");
}

/* A 1, 2 or 5 times a power of ten at least x. */
static double nice_step(double x)
{
	double p = pow(10.0, floor(log10(x)));
	double m = x / p;
	return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
}

/* For a narrow dumb plot, an x tic step that keeps the labels apart
 * (gnuplot picks tics from the range alone and lets them collide). */
static void write_xtics(gp_buf *b, const plot_spec *spec, int width)
{
	double lo = INFINITY, hi = -INFINITY;
	for (int i = 0; i < spec->nseries && i < PLOT_MAX_SERIES; i++) {
		const plot_series *s = &spec->series[i];
		size_t st = s->stride ? s->stride : 1;
		for (size_t k = 0; s->x && k < s->n; k++) {
			double x = s->x[k * st];
			if (isfinite(x))
				lo = fmin(lo, x), hi = fmax(hi, x);
		}
	}
	if (!(hi > lo))
		return;
	/* the finest 1-2-5 step whose labels fit with two blanks between */
	int avail = width - 11;
	for (int room = avail / 2; room >= 1; room--) {
		double step = nice_step((hi - lo) / room);
		int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
		char l1[40], l2[40];
		snprintf(l1, sizeof l1, "%.*f", dec, lo);
		snprintf(l2, sizeof l2, "%.*f", dec, hi);
		int len = (int)(strlen(l1) > strlen(l2) ? strlen(l1) : strlen(l2));
		int nt = (int)floor((hi - lo) / step) + 1;
		if (nt * (len + 2) <= avail) {
			gp_buf_printf(b, "set xtics %.9g\n", step);
			return;
		}
	}
}

/* The part of a batch shared by every terminal: labels, data, plot (dumb:
 * 0, or the dumb terminal's width). */
static int write_plot(gp_buf *b, const plot_spec *spec, size_t buckets, int dumb)
{
	if (spec->title[0]) {
		gp_buf_puts(b, "set title ");
		buf_quoted(b, spec->title);
		gp_buf_puts(b, " noenhanced\n");
	}
	/* noenhanced: text as written (braking_truck, not braking subscript t) */
	gp_buf_puts(b, "set xlabel ");
	buf_quoted(b, spec->xlabel);
	gp_buf_puts(b, " noenhanced\nset ylabel ");
	buf_quoted(b, spec->ylabel);
	gp_buf_puts(b, " noenhanced\n");
	if (dumb) {
		gp_buf_puts(b, "set key below horizontal samplen 2\nset xtics nomirror\nset ytics nomirror\nset "
			       "border 3\n"
			       "set autoscale xfix\n");
		if (dumb > 1)
			write_xtics(b, spec, dumb);
	} else
		gp_buf_puts(b, "set key top right\nset grid\n");
	int used = 0;
	for (int i = 0; i < spec->nseries && i < PLOT_MAX_SERIES; i++) {
		if (spec->series[i].n == 0 || !spec->series[i].x || !spec->series[i].y)
			continue;
		write_block(b, i, &spec->series[i], buckets);
		used++;
	}
	if (!used)
		return -1;
	gp_buf_puts(b, "plot ");
	int first = 1;
	for (int i = 0; i < spec->nseries && i < PLOT_MAX_SERIES; i++) {
		if (spec->series[i].n == 0 || !spec->series[i].x || !spec->series[i].y)
			continue;
		gp_buf_printf(b, "%s$S%d using 1:2 with lines", first ? "" : ", ", i);
		if (!dumb)
			gp_buf_puts(b, " lw 1.5");
		gp_buf_puts(b, " title ");
		buf_quoted(b, spec->series[i].title);
		gp_buf_puts(b, " noenhanced");
		first = 0;
	}
	gp_buf_puts(b, "\n");
	return 0;
}

static void write_markers(gp_buf *b, unsigned seq, char *out_marker, char *err_marker, size_t size)
{
	snprintf(out_marker, size, "VBIX_END_%u", seq);
	snprintf(err_marker, size, "VBIX_SYNC_%u", seq);
	gp_buf_printf(b, "set output\nset print '-'\nprint '%s'\nset print\nprint '%s'\n", out_marker, err_marker);
}

/* Removes the form feeds and trailing blanks of the dumb text, in place. */
static void tidy_dumb(char *s)
{
	char *w = s;
	char *line_start = s;
	for (char *r = s; *r; r++) {
		if (*r == '\f' || *r == '\r')
			continue;
		if (*r == '\n') {
			while (w > line_start && w[-1] == ' ')
				w--;
			*w++ = '\n';
			line_start = w;
			continue;
		}
		*w++ = *r;
	}
	while (w > line_start && w[-1] == ' ')
		w--;
	*w = '\0';
}

/* Runs one plot (dumb: 0, or the dumb terminal's width in characters):
 * cmd (the terminal and output already set) gets the plot
 * and the markers; on success *out holds gnuplot's stdout before the marker
 * (NUL-terminated) and g->last_error the gist of its stderr. cmd is freed. */
static int gp_batch(gp_session *g, gp_buf *cmd, const plot_spec *spec, size_t buckets, int dumb, gp_buf *out,
		    vbix_error *err)
{
	gp_buf eb = {0};
	char om[32], em[32];
	int rc = 0;
	if (write_plot(cmd, spec, buckets, dumb) < 0)
		rc = vbix_fail(err, VBIX_EINPUT, "nothing to plot");
	write_markers(cmd, ++g->seq, om, em, sizeof om);
	if (!rc && cmd->oom)
		rc = vbix_fail(err, VBIX_ENOMEM, "out of memory");
	if (!rc)
		rc = gp_exchange(g, cmd, om, em, out, &eb, err);
	free(cmd->p);
	if (rc) {
		free(out->p), free(eb.p);
		out->p = NULL;
		return rc;
	}
	char *mark = memmem(out->p, out->len, om, strlen(om));
	*mark = '\0';
	char *emark = memmem(eb.p, eb.len, em, strlen(em));
	gp_gist_error(eb.p, (size_t)(emark - eb.p), g->last_error, sizeof g->last_error);
	free(eb.p);
	return 0;
}

/* Draws spec with the dumb terminal (see gnuplot.h). */
int gp_render_dumb(gp_session *g, const plot_spec *spec, int w, int h, char **text, vbix_error *err)
{
	*text = NULL;
	if (!g)
		return vbix_fail(err, VBIX_EINPUT, GP_NOT_FOUND);
	if (w < 10 || h < 5)
		return vbix_fail(err, VBIX_EINPUT, "plot area %dx%d is too small", w, h);
	if (gp_ensure(g, err))
		return err ? (int)err->code : VBIX_EINPUT;
	gp_buf cmd = {0}, out = {0};
	gp_buf_printf(&cmd, "reset\nset term dumb size %d,%d mono\nset output\n", w, h);
	int rc = gp_batch(g, &cmd, spec, (size_t)(w > 20 ? 2 * w : 40), w, &out, err);
	if (rc)
		return rc;
	tidy_dumb(out.p);
	if (!strchr(out.p, '\n') && strlen(out.p) < 2) {
		free(out.p);
		return vbix_fail(err, VBIX_EINPUT, "%s", g->last_error[0] ? g->last_error : "gnuplot drew nothing");
	}
	*text = out.p;
	return 0;
}

static const char *extension(const char *path)
{
	const char *dot = strrchr(path, '.');
	const char *slash = strrchr(path, '/');
	return dot && (!slash || dot > slash) ? dot + 1 : "";
}

/* Strips the form feed and trailing blanks from the text rendering in path
 * (size bytes), every write checked. */
static int tidy_file(gp_session *g, const char *path, long size, vbix_error *err)
{
	FILE *f = fopen(path, "rb");
	char *txt = f ? malloc((size_t)size + 1) : NULL;
	int ok = txt && fread(txt, 1, (size_t)size, f) == (size_t)size;
	if (f)
		fclose(f);
	if (!ok) {
		free(txt);
		g->write_failed = 1;
		return vbix_fail(err, VBIX_EINPUT, "cannot read back %s", path);
	}
	txt[size] = '\0';
	tidy_dumb(txt);
	FILE *o = fopen(path, "wb");
	int e = 0;
	if (!o || fputs(txt, o) == EOF || fputc('\n', o) == EOF)
		e = errno ? errno : EIO;
	if (o && fclose(o) != 0 && !e)
		e = errno ? errno : EIO;
	free(txt);
	if (e) {
		g->write_failed = 1;
		return vbix_fail(err, VBIX_EINPUT, "cannot write %s: %s", path, strerror(e));
	}
	return 0;
}

int gp_write_failed(const gp_session *g)
{
	return g ? g->write_failed : 0;
}

/* Writes spec to a file, terminal from the extension (see gnuplot.h). */
int gp_render_file(gp_session *g, const plot_spec *spec, const char *path, int w, int h, vbix_error *err)
{
	const char *ext = extension(path);
	char term[96];
	int dumb = 0;
	if (w <= 0)
		w = 1000;
	if (h <= 0)
		h = 600;
	if (!strcasecmp(ext, "png"))
		snprintf(term, sizeof term, "pngcairo size %d,%d enhanced font ',10'", w, h);
	else if (!strcasecmp(ext, "svg"))
		snprintf(term, sizeof term, "svg size %d,%d enhanced font 'sans,10'", w, h);
	else if (!strcasecmp(ext, "pdf"))
		snprintf(term, sizeof term, "pdfcairo size 6in,4in enhanced font ',9'");
	else if (!strcasecmp(ext, "sixel")) /* the explorer's plots on a sixel terminal */
		snprintf(term, sizeof term, "sixelgd size %d,%d truecolor font ',9'", w, h);
	else if (!strcasecmp(ext, "txt")) {
		if (w > 300)
			w = 100;
		snprintf(term, sizeof term, "dumb size %d,%d mono", w, h > 200 ? 30 : h);
		dumb = w;
	} else
		return vbix_fail(err, VBIX_EINPUT,
				 "cannot tell the plot format of '%s': use .png, .svg, .pdf or .txt", path);
	if (!g)
		return vbix_fail(err, VBIX_EINPUT, GP_NOT_FOUND);
	g->write_failed = 0;
	if (gp_ensure(g, err))
		return err ? (int)err->code : VBIX_EINPUT;
	FILE *probe = fopen(path, "wb"); /* a clear message, and no plot sent to stdout */
	if (!probe) {
		g->write_failed = 1;
		return vbix_fail(err, VBIX_EINPUT, "cannot write %s: %s", path, strerror(errno));
	}
	fclose(probe);
	gp_buf cmd = {0}, out = {0};
	gp_buf_printf(&cmd, "reset\nset term %s\nset output ", term);
	buf_quoted(&cmd, path);
	gp_buf_puts(&cmd, "\n");
	int rc = gp_batch(g, &cmd, spec, dumb ? 200 : (size_t)(w > 500 ? 2 * w : 1000), dumb, &out, err);
	free(out.p);
	if (rc)
		return rc;
	FILE *f = fopen(path, "rb");
	long size = -1;
	if (f) {
		fseek(f, 0, SEEK_END);
		size = ftell(f);
		fclose(f);
	}
	if (size <= 0) {
		g->write_failed = 1;
		return vbix_fail(err, VBIX_EINPUT, "%s not written%s%s", path, g->last_error[0] ? ": " : "",
				 g->last_error);
	}
	if (dumb)
		return tidy_file(g, path, size, err);
	return 0;
}
