/* What each results line means (explain.h). The first entry whose word
 * occurs in the line wins, so the specific words come first. */
#include "explain.h"

#include <string.h>

static const struct {
	const char *word;
	tui_explain_entry e;
} entries[] = {
	{"moment DAF",
	 {"moment DAF",
	  "The dynamic amplification of the bending moment at sim.x_obs: the largest moment during the passage "
	  "divided by the largest moment the axles' static loads give at their positions. 1 = no dynamic effect."}},
	{"DAF",
	 {"DAF (dynamic amplification factor)",
	  "The largest midspan deflection during the passage without the TMD divided by the static deflection "
	  "P L^3 / (48 E I) of the intact beam under the vehicle's weight at midspan. Above 1 the moving, "
	  "bouncing vehicle deflects the bridge more than the same weight at rest."}},
	{"detun",
	 {"detuning",
	  "A TMD is tuned to the first frequency of the beam it was designed for (tmd.tune_to: the intact beam). "
	  "A crack lowers that frequency, so the TMD's own frequency no longer matches: detuned +2 % means the "
	  "TMD is 2 % above the cracked beam's f1 times the tuning ratio nu. A detuned TMD controls less."}},
	{"tuned",
	 {"detuning",
	  "The TMD is tuned to the first frequency of the beam it was designed for (tmd.tune_to). 'on tune': "
	  "its frequency is nu times the current f1. A crack lowers f1 and detunes a TMD designed for the "
	  "intact beam."}},
	{"nu",
	 {"nu (tuning ratio)",
	  "nu = omega_TMD / omega_1: the TMD's natural frequency over the beam's first natural frequency. The "
	  "rules (tmd.rule, e.g. Den Hartog 1 / (1 + mu)) choose it from the mass ratio mu so that the two "
	  "resonance peaks of the controlled beam are equal."}},
	{"zeta",
	 {"zeta (damping ratio)",
	  "The TMD's damping ratio c / (2 m omega_TMD) (tmd.damping, e.g. sqrt(mu / 2)); the beam has its own, "
	  "bridge.zeta. Too little damping: the TMD rings; too much: it locks to the beam and does nothing."}},
	{"contact",
	 {"contact force",
	  "The smallest force between the tyre and the road while the vehicle is on the span (kN). It starts at "
	  "the static axle load and dips as the body bounces; below zero (LIFT-OFF) the tyre would leave the "
	  "road, which the linear model does not allow for."}},
	{"LIFT",
	 {"lift-off",
	  "The contact force went below zero: the tyre would leave the road. The model keeps it attached, so the "
	  "numbers after that are not physical."}},
	{"stroke",
	 {"TMD stroke",
	  "The largest motion of the TMD's mass relative to the beam under it, |z - w(x_TMD)| (mm). A real TMD "
	  "has limited travel: a stroke larger than its gap means it hits its stops."}},
	{"control",
	 {"control %",
	  "100 (peak without TMD - peak with TMD) / peak without TMD. Positive (green, bold): the TMD reduces "
	  "that peak; negative (red, '!'): it makes it worse. Over a short passage a TMD has little time to act, "
	  "so a few % is usual; it works best in the free vibration after the vehicle leaves."}},
	{"Hz",
	 {"frequencies",
	  "The first natural frequencies of the cracked beam and, after x, their ratio to the intact beam's. A "
	  "crack softens the beam, so each ratio is at most 1; a crack at a node of a mode leaves it unchanged."}},
	{"axle",
	 {"axles",
	  "Per axle of a multi-axle vehicle: its static load, where it is behind axle 1, and its smallest contact "
	  "force without and with the TMD."}},
	{"kN",
	 {"force or moment",
	  "Peak load effects in kN or kN m: the bending moment and shear force at sim.x_obs, or at a crack (the "
	  "largest sagging moment, which opens the crack)."}},
	{"disp",
	 {"peak displacement",
	  "The largest |deflection| (bridge at sim.x_obs, the vehicle's body and wheel) over the phase shown "
	  "(f: overall, passage, free), without the TMD, with it, and the control %."}},
	{"acc",
	 {"peak acceleration",
	  "The largest |acceleration| over the phase shown, without and with the TMD. Bridge acceleration "
	  "matters for comfort on footbridges; body acceleration for the vehicle's ride."}},
	{"vel",
	 {"peak velocity", "The largest |velocity| over the phase shown, without and with the TMD."}},
	{"%",
	 {"control %",
	  "100 (peak without TMD - peak with TMD) / peak without TMD. Positive (green, bold): the TMD reduces "
	  "that peak; negative (red, '!'): it makes it worse. Over a short passage a TMD has little time to act, "
	  "so a few % is usual; it works best in the free vibration after the vehicle leaves."}},
};

static const tui_explain_entry general = {
	"results",
	"Peaks of the run without and with the TMD and the control %; below them the DAF, the contact force, the "
	"TMD's stroke, the frequencies and the TMD's design. Up/Down select a line, Enter or i explains it."};

const tui_explain_entry *tui_explain(const char *line)
{
	for (size_t i = 0; i < sizeof entries / sizeof entries[0]; i++) {
		const char *w = entries[i].word;
		const char *p = strstr(line, w);
		if (!p)
			continue;
		/* "nu" and "zeta" as words, not inside others ("number") */
		size_t n = strlen(w);
		if ((!strcmp(w, "nu") || !strcmp(w, "zeta")) &&
		    ((p > line && p[-1] >= 'a' && p[-1] <= 'z') || (p[n] >= 'a' && p[n] <= 'z')))
			continue;
		return &entries[i].e;
	}
	return &general;
}
