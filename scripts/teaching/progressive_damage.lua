#!/usr/bin/env vbix
-- Teaching: progressive damage with several cracks. A beam cracks at 18 m,
-- the crack deepens, then more cracks open at 30 m and 10 m. Each stage
-- lowers the frequencies (the modes feel each crack where they bend), the
-- TMD tuned to the intact beam drifts off tune, and the passage response
-- grows. Cracks are given as an array: crack = {{depth, x}, {depth, x}}
-- sets crack.*, crack2.*, ... Writes progressive_damage.csv and .png.
local P = vbix.params{
	description = "Progressive damage: one crack deepening, then three cracks; frequencies, TMD tuning, response",
	{"speed", 80.0, "km/h", "vehicle speed", min = 10, max = 200},
	{"fast", false, "", "no effect: six stages are quick"},
}

local stages = {
	{"intact", {}},
	{"crack at 18 m, CDR 0.1", {{depth = 0.1, x = 18}}},
	{"crack at 18 m, CDR 0.3", {{depth = 0.3, x = 18}}},
	{"+ crack at 30 m, CDR 0.2", {{depth = 0.3, x = 18}, {depth = 0.2, x = 30}}},
	{"+ crack at 10 m, CDR 0.2", {{depth = 0.3, x = 18}, {depth = 0.2, x = 30}, {depth = 0.2, x = 10}}},
	{"all three at CDR 0.35", {{depth = 0.35, x = 18}, {depth = 0.35, x = 30}, {depth = 0.35, x = 10}}},
}

local base = vbix.model{vehicle = {v0 = P.speed .. "km/h"}, crack = {depth = 0}}
local f1u = base:modes()[1].f_hz
local fz = base:tmds()[1].f_hz
vbix.printf("The TMD is tuned once, for the intact beam: f_TMD = %.4f Hz (f1 = %.4f Hz).", fz, f1u)
local shown, csv, xs, r1, r2, r3 = {}, {}, {}, {}, {}, {}
for i, st in ipairs(stages) do
	local m = #st[2] > 0 and base:with{crack = st[2]} or base
	local md = m:modes()
	local fopt = m:with{tmd = {tune_to = "damaged"}}:tmds()[1].f_hz
	local r = m:run()
	local row = {st[1], md[1].ratio, md[2].ratio, md[3].ratio, 100 * (fz - fopt) / fopt,
		1000 * r.cases.no_tmd.overall.bridge_disp, r.control_pct.overall.bridge_acc}
	shown[i] = row
	csv[i] = {i - 1, st[1], row[2], row[3], row[4], row[5], row[6], row[7]}
	xs[i], r1[i], r2[i], r3[i] = i - 1, md[1].ratio, md[2].ratio, md[3].ratio
end
vbix.print_table({"stage", "f1 ratio", "f2 ratio", "f3 ratio", "TMD detuning (%)", "peak deflection (mm)",
	"acc. control (%)"}, shown, {"%s", "%.4f", "%.4f", "%.4f", "%+.2f", "%.3f", "%.2f"})
print("Each mode feels a crack by its curvature there, about theta sin^2(j pi a / L): the crack at 30 m")
print("(2/3 of the span) sits on a curvature node of mode 3, which does not move at that stage, and the")
print("one at 10 m hits mode 2 hardest. Every crack lowers f1 further and the damper drifts off tune.")
vbix.write_csv("progressive_damage.csv", {"stage (-)", "description", "f1 ratio (-)", "f2 ratio (-)",
	"f3 ratio (-)", "TMD detuning (%)", "peak midspan deflection (mm)", "control bridge_acc (%)"}, csv)
vbix.plot{title = "Progressive damage: frequency ratios by stage", xlabel = "damage stage (-)",
	ylabel = "omega_d / omega_u (-)", series = {{x = xs, y = r1, title = "mode 1"}, {x = xs, y = r2, title = "mode 2"},
		{x = xs, y = r3, title = "mode 3"}}, file = "progressive_damage.png"}
