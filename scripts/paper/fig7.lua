#!/usr/bin/env vbix
-- Fig. 7 of the paper: the peak response control of the TMD (mu = 3 %) on
-- the intact beam over a range of speeds: 100 (peak without - peak with) /
-- peak without, for the midspan displacement, velocity and acceleration
-- over the whole run. Writes fig7.csv and fig7.png.
local P = vbix.params{
	description = "Fig. 7: peak response control vs vehicle speed, intact beam",
	{"vmin", 40.0, "km/h", "lowest speed", min = 1},
	{"vmax", 120.0, "km/h", "highest speed", min = 1},
	{"step", 2.0, "km/h", "speed step", min = 0.1},
	{"fast", false, "", "speed step 20 km/h"},
}

local step = P.fast and 20 or P.step
local speeds = vbix.range(P.vmin, P.vmax, step)
local kmh = {}
for i, v in ipairs(speeds) do kmh[i] = v .. "km/h" end
local rows = vbix.model{crack = {depth = 0}}:sweep({{"vehicle.v0", kmh}})

local keys = {"bridge_disp", "bridge_vel", "bridge_acc"}
local csv, series = {}, {}
for i, row in ipairs(rows) do
	assert(row.ok, row.error)
	csv[i] = {speeds[i]}
	for _, k in ipairs(keys) do csv[i][#csv[i] + 1] = row.control_pct.overall[k] end
end
for j, k in ipairs(keys) do
	series[j] = {x = speeds, y = vbix.column(csv, function(r) return r[j + 1] end), title = k:gsub("_", " ")}
end
vbix.write_csv("fig7.csv", {"v (km/h)", "control bridge_disp (%)", "control bridge_vel (%)", "control bridge_acc (%)"}, csv)
vbix.plot{title = "Fig. 7: peak response control of the TMD, intact beam (mu 3 %)", xlabel = "vehicle speed (km/h)",
	ylabel = "peak response control (%)", series = series, file = "fig7.png"}

vbix.printf("Fig. 7: peak response control (%%) of the bridge midspan, intact beam, %g to %g km/h (%d speeds)",
	P.vmin, P.vmax, #speeds)
local shown, mean = {}, {}
for j, k in ipairs(keys) do
	local col = series[j].y
	local lo, hi, sum = math.huge, -math.huge, 0
	for _, v in ipairs(col) do lo, hi, sum = math.min(lo, v), math.max(hi, v), sum + v end
	mean[j] = sum / #col
	shown[j] = {k, lo, mean[j], hi}
end
vbix.print_table({"response", "min (%)", "mean (%)", "max (%)"}, shown, "%.2f")
print("paper: a comparatively better performance in reducing the peak acceleration.")
vbix.printf("vbix: mean control of the acceleration %.2f %% vs displacement %.2f %%: the pattern %s", mean[3], mean[1],
	(mean[3] > mean[1]) and "holds" or "does not hold")
