#!/usr/bin/env vbix
-- Table 3 of the paper: the optimal tuning ratio of a TMD re-tuned to the
-- cracked beam, nu_m = nu * omega_d / omega_u, for a crack at a/L = 0.4 on
-- the 45 m and 15 m spans (nu = 0.9691 from Ghosh and Basu, mu = zeta = 3 %).
-- Prints our values next to the paper's and fails if any differs by more
-- than tol. Writes table3.csv and table3.png.
local P = vbix.params{
	description = "Table 3: optimal tuning ratio of the TMD on the cracked beam, L = 45 m and 15 m",
	{"tol", 1e-4, "", "allowed difference from the paper's values", min = 0},
	{"fast", false, "", "no effect: the table is quick"},
	{"plot", true, "", "write table3.png"},
}

local cdrs = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35}
local paper = {
	{span = 45, preset = "pakrashi", nu_m = {0.9632, 0.9579, 0.9527, 0.9471, 0.9406, 0.9327, 0.9226}},
	{span = 15, preset = "pakrashi15", nu_m = {0.9517, 0.9365, 0.9221, 0.9071, 0.8902, 0.8703, 0.8462}},
}
local paper_nu = 0.9691

print("Table 3: optimal tuning ratio for the damaged beam, nu_m = nu * omega_d / omega_u, a/L = 0.4")
local rows, shown, worst, bad = {}, {}, 0, 0
local series = {}
for _, case in ipairs(paper) do
	local intact = vbix.model(case.preset)
	local nu = vbix.tune(intact:get("tmd.rule"), intact:get("tmd.mu"), intact:get("bridge.zeta"))
	local f1 = intact:modes()[1].f_hz
	local xs, ours = {}, {}
	for i, cdr in ipairs(cdrs) do
		-- re-tuned to the cracked beam: the engine's TMD frequency over the intact f1
		local m = intact:with{crack = {depth = cdr}, tmd = {tune_to = "damaged"}}
		local ratio = m:modes()[1].ratio
		local nu_m = m:tmds()[1].f_hz / f1
		assert(math.abs(nu_m - nu * ratio) < 1e-12, "tune_to = damaged must give nu * omega_d / omega_u")
		local diff = nu_m - case.nu_m[i]
		local ok = math.abs(diff) <= P.tol
		worst = math.max(worst, math.abs(diff))
		if not ok then bad = bad + 1 end
		rows[#rows + 1] = {case.span, cdr, ratio, nu, nu_m, case.nu_m[i], diff}
		shown[#shown + 1] = {case.span, cdr, ratio, nu_m, case.nu_m[i], diff, ok and "ok" or "DIFFERS"}
		xs[i], ours[i] = cdr, nu_m
	end
	series[#series + 1] = {x = xs, y = ours, title = string.format("vbix, L = %d m", case.span)}
	series[#series + 1] = {x = xs, y = case.nu_m, title = string.format("paper, L = %d m", case.span)}
	vbix.printf("L = %d m: nu (undamaged) = %.5f (paper %.4f)", case.span, nu, paper_nu)
end
print()
vbix.print_table({"L (m)", "CDR", "omega_d/omega_u", "nu_m vbix", "nu_m paper", "difference", ""}, shown,
	{"%d", "%.2f", "%.6f", "%.6f", "%.4f", "%+.1e", "%s"})
print()
vbix.printf("largest difference %.2e (tolerance %.0e): %d of %d values within it", worst, P.tol, #shown - bad, #shown)

vbix.write_csv("table3.csv", {"L (m)", "CDR (-)", "omega_d/omega_u (-)", "nu (-)", "nu_m vbix (-)",
	"nu_m paper (-)", "difference (-)"}, rows)
if P.plot then
	vbix.plot{title = "Table 3: optimal tuning ratio of the re-tuned TMD (a/L = 0.4)",
		xlabel = "crack depth ratio CDR (-)", ylabel = "nu_m = nu omega_d / omega_u (-)",
		series = series, file = "table3.png"}
end
if bad > 0 then
	error(string.format("Table 3: %d value(s) differ from the paper by more than %g", bad, P.tol))
end
