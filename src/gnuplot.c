/* STUB: the gnuplot module (issue 3). */
#include "gnuplot.h"

gp_session *gp_open(vbix_error *err)
{
	vbix_fail(err, VBIX_EINPUT, "gnuplot support not built yet");
	return NULL;
}

void gp_close(gp_session *g)
{
	(void)g;
}

int gp_alive(const gp_session *g)
{
	(void)g;
	return 0;
}

int gp_render_dumb(gp_session *g, const plot_spec *spec, int w, int h, char **text, vbix_error *err)
{
	(void)g, (void)spec, (void)w, (void)h, (void)text;
	return vbix_fail(err, VBIX_EINPUT, "gnuplot support not built yet");
}

int gp_render_file(gp_session *g, const plot_spec *spec, const char *path, int w, int h, vbix_error *err)
{
	(void)g, (void)spec, (void)path, (void)w, (void)h;
	return vbix_fail(err, VBIX_EINPUT, "gnuplot support not built yet");
}
