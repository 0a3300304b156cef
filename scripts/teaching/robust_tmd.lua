#!/usr/bin/env vbix
-- Teaching: a TMD that survives the crack. The nominal TMD (Ghosh-Basu
-- tuning, sqrt(mu)/2 damping) is tuned to the intact beam; as a crack grows
-- the beam's frequency falls and the damper detunes. vbix.design chooses
-- nu and zeta_z to minimise the WORST peak over crack depths 0..delta_max
-- by direct search on the passages (a grid, then a compass search), and
-- this scenario shows what that buys at every depth and what it costs on
-- the intact beam. Writes robust_tmd.csv and robust_tmd.png.
local P = vbix.params{
	description = "Nominal vs robust TMD: the control of the peak against crack depth",
	{"response", "bridge_acc", "", "peak minimised", choices = {"bridge_disp", "bridge_vel", "bridge_acc",
		"body_acc", "wheel_acc", "moment"}},
	{"delta_max", 0.35, "", "largest crack depth ratio", min = 0.01, max = 0.9},
	{"objective", "peak", "", "minimise the worst peak, or the lowest control %", choices = {"peak", "control"}},
	{"fast", false, "", "three modes, three depths and a 3 x 3 grid"},
}

local m = P.fast and vbix.model{sim = {modes = 3}} or vbix.model()
local opts = {model = m, response = P.response, delta_max = P.delta_max, objective = P.objective}
if P.fast then
	opts.depths, opts.nu, opts.zeta, opts.tol = 3, {0.6, 1.0, 3}, {0.05, 0.65, 3}, 0.01
end
local d = vbix.design(opts)

vbix.printf("Worst %s peak (%s) over crack depths 0..%g:", d.response, d.unit, P.delta_max)
local rows = {}
for i, name in ipairs{"nominal", "robust"} do
	local p = d[name]
	rows[i] = {name, p.nu, p.zeta, p.worst, p.worst_depth, p.control_at_worst, p.control_intact}
end
vbix.print_table({"design", "nu", "zeta_z", "worst peak", "at depth", "control there (%)", "intact control (%)"},
	rows, {"%s", "%.4f", "%.4f", "%.5g", "%.2f", "%.2f", "%.2f"})
local depth, cn, cr, csv = {}, {}, {}, {}
for i, r in ipairs(d.depths) do
	depth[i], cn[i], cr[i] = r.depth, r.control_nominal, r.control_robust
	csv[i] = {r.depth, r.no_tmd, r.nominal, r.robust, r.control_nominal, r.control_robust}
end
vbix.print_table({"crack depth", "no TMD", "nominal", "robust", "nominal control (%)", "robust control (%)"}, csv,
	{"%.3f", "%.5g", "%.5g", "%.5g", "%.2f", "%.2f"})
vbix.printf("%d designs, %d passages. A robust design gives up some of the intact beam's control (if the",
	d.designs, d.runs)
print("nominal one is good there) to keep the damper from making the cracked beam worse.")
if d.robust.on_bound then
	print("The robust design is on the edge of the search grid: widen nu or zeta for a better one.")
end
local u = " (" .. d.unit .. ")"
vbix.write_csv("robust_tmd.csv", {"depth (-)", "no_tmd" .. u, "nominal" .. u, "robust" .. u,
	"control_nominal (%)", "control_robust (%)"}, csv)
vbix.plot{title = "Control of the " .. d.response .. " peak against crack depth", xlabel = "crack depth ratio (-)",
	ylabel = "peak control (%)", series = {{x = depth, y = cn, title = "nominal (Ghosh-Basu)"},
		{x = depth, y = cr, title = "robust (worst case over the depths)"}}, file = "robust_tmd.png"}
