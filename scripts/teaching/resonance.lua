#!/usr/bin/env vbix
-- Teaching: the resonance speed of a moving load. A constant force P
-- crossing a simply supported beam at speed v pushes mode 1 with the
-- frequency pi v / L; at v = 2 f1 L (speed parameter alpha = v / (2 f1 L)
-- = 1) that equals the beam's own frequency. Long before that the dynamic
-- amplification factor (DAF: peak midspan deflection / static deflection
-- under P at midspan) climbs to about 1.7 near alpha = 0.6 (Fryba).
-- Writes resonance.csv and resonance.png.
local P = vbix.params{
	description = "Resonance speed of a moving load: DAF against the speed parameter alpha = v / (2 f1 L)",
	{"preset", "pakrashi", "", "the bridge"},
	{"alpha_max", 1.2, "", "largest speed parameter", min = 0.1, max = 3},
	{"fast", false, "", "fewer speeds"},
}

local base = vbix.model(P.preset, {vehicle = {model = "force"}, crack = {depth = 0}, tmd = {count = 0}})
local L, f1 = base:get("bridge.L"), base:modes()[1].f_hz
local v_res = 2 * f1 * L
vbix.printf("A constant force P crosses the %g m span of preset '%s'.", L, P.preset)
vbix.printf("Mode 1 is at f1 = %.4f Hz, so the resonance speed is v = 2 f1 L = %.1f m/s = %.0f km/h:", f1, v_res,
	v_res * 3.6)
print("far above road speeds for a long bridge, but the DAF grows well before it.")

local alphas = vbix.linspace(0.05, P.alpha_max, P.fast and 6 or 47)
local speeds = {}
for i, a in ipairs(alphas) do
	speeds[i] = math.min(a * v_res, 150)
end
local series, csv = {}, {}
for k, zeta in ipairs{0, base:get("bridge.zeta")} do
	local rows = base:with{bridge = {zeta = zeta}}:sweep({{"vehicle.v0", speeds}})
	local daf, best, best_a = {}, 0, 0
	for i, row in ipairs(rows) do
		assert(row.ok, row.error)
		daf[i] = row.cases.no_tmd.overall.bridge_disp / base:static_deflection()
		if daf[i] > best then best, best_a = daf[i], speeds[i] / v_res end
		csv[#csv + 1] = {zeta, speeds[i] / v_res, speeds[i], speeds[i] * 3.6, daf[i]}
	end
	series[k] = {x = vbix.column(rows, function(r) return r["vehicle.v0"] / v_res end), y = daf,
		title = string.format("damping %g %%", 100 * zeta)}
	vbix.printf("damping %4.1f %%: largest DAF %.3f at alpha = %.2f (v = %.0f km/h)", 100 * zeta, best, best_a,
		best_a * v_res * 3.6)
end
vbix.write_csv("resonance.csv", {"zeta (-)", "alpha (-)", "v (m/s)", "v (km/h)", "DAF (-)"}, csv)
vbix.plot{title = "Moving force: dynamic amplification vs speed parameter", xlabel = "alpha = v / (2 f1 L) (-)",
	ylabel = "DAF = peak / static midspan deflection (-)", series = series, file = "resonance.png"}
print("Fryba's undamped series gives a largest DAF of about 1.7 near alpha = 0.6; damping lowers it.")
vbix.printf("At 80 km/h alpha is only %.2f: the paper's case is quasi-static.", 80 / 3.6 / v_res)
