#!/usr/bin/env vbix
-- Figs. 8 and 9 of the paper: the peak response control of the TMD
-- (mu = 3 %, tuned to the intact beam) against vehicle speed and crack depth
-- ratio (crack at 18 m), for the bridge midspan (Fig. 8) and the vehicle
-- body (Fig. 9). The full grid is the benchmark sweep of the engine issue:
-- CDR 0 to 0.35 step 0.05, 40 to 120 km/h step 2 (328 points, 656 runs).
-- Writes fig8_9.csv, fig8_<quantity>.png and fig9_<quantity>.png.
local P = vbix.params{
	description = "Figs. 8-9: peak response control vs speed and crack depth, bridge and vehicle",
	{"vmin", 40.0, "km/h", "lowest speed", min = 1},
	{"vmax", 120.0, "km/h", "highest speed", min = 1},
	{"step", 2.0, "km/h", "speed step", min = 0.1},
	{"cdr_max", 0.35, "", "deepest crack", min = 0, max = 0.9},
	{"fast", false, "", "speed step 20 km/h and CDR 0, 0.2, 0.35"},
}

local speeds = vbix.range(P.vmin, P.vmax, P.fast and 20 or P.step)
local cdrs = P.fast and {0, 0.2, P.cdr_max} or vbix.range(0, P.cdr_max, 0.05)
local kmh = {}
for i, v in ipairs(speeds) do kmh[i] = v .. "km/h" end
local rows = vbix.model():sweep({{"crack.depth", cdrs}, {"vehicle.v0", kmh}})

local figs = {
	{fig = "fig8", what = "bridge midspan", keys = {"bridge_disp", "bridge_vel", "bridge_acc"}},
	{fig = "fig9", what = "vehicle body", keys = {"body_disp", "body_vel", "body_acc"}},
}
local csv = {}
for i, row in ipairs(rows) do
	assert(row.ok, row.error)
	local r = {row["crack.depth"], row["vehicle.v0"] * 3.6}
	for _, f in ipairs(figs) do
		for _, k in ipairs(f.keys) do r[#r + 1] = row.control_pct.overall[k] end
	end
	csv[i] = r
end
local header = {"CDR (-)", "v (km/h)"}
for _, f in ipairs(figs) do
	for _, k in ipairs(f.keys) do header[#header + 1] = "control " .. k .. " (%)" end
end
vbix.write_csv("fig8_9.csv", header, csv)

-- one figure per quantity, a line per crack depth; rows run speed fastest
local ns = #speeds
local summary = {}
for fi, f in ipairs(figs) do
	for ki, k in ipairs(f.keys) do
		local col = 2 + 3 * (fi - 1) + ki
		local series = {}
		for ci, cdr in ipairs(cdrs) do
			local y = {}
			for si = 1, ns do y[si] = csv[(ci - 1) * ns + si][col] end
			series[ci] = {x = speeds, y = y, title = string.format("CDR %.2f", cdr)}
			local lo, sum = math.huge, 0
			for _, v in ipairs(y) do lo, sum = math.min(lo, v), sum + v end
			summary[#summary + 1] = {k, cdr, lo, sum / #y}
		end
		local q = k:gsub("^%a+_", "")
		vbix.plot{title = string.format("Fig. %s: peak %s control of the %s vs speed and crack depth",
				f.fig:sub(4), q, f.what),
			xlabel = "vehicle speed (km/h)", ylabel = "peak response control (%)", series = series,
			file = f.fig .. "_" .. q .. ".png"}
	end
end

vbix.printf("Figs. 8-9: peak response control (%%) over %g to %g km/h, crack at 18 m, TMD tuned to the intact beam",
	P.vmin, P.vmax)
vbix.print_table({"response", "CDR", "min over speeds (%)", "mean over speeds (%)"}, summary,
	{"%s", "%.2f", "%.2f", "%.2f"})
local function mean_of(key)
	local s, n = 0, 0
	for _, r in ipairs(summary) do
		if r[1] == key then s, n = s + r[4], n + 1 end
	end
	return s / n
end
local function min_at(key, cdr)
	for _, r in ipairs(summary) do
		if r[1] == key and math.abs(r[2] - cdr) < 1e-9 then return r[3] end
	end
end
print("paper: deeper cracks detune the TMD and the control deteriorates in a speed range; the control")
print("       of the vehicle's accelerations is the most significant.")
local worse = min_at("bridge_acc", cdrs[#cdrs]) < min_at("bridge_acc", 0)
vbix.printf("vbix: min bridge_acc control %.2f %% intact, %.2f %% at CDR %.2f (%s); mean body_acc control %.2f %%,",
	min_at("bridge_acc", 0), min_at("bridge_acc", cdrs[#cdrs]), cdrs[#cdrs], worse and "worse" or "not worse",
	mean_of("body_acc"))
vbix.printf("      mean bridge_acc %.2f %%: the pattern %s", mean_of("bridge_acc"),
	(worse and mean_of("body_acc") > mean_of("bridge_acc")) and "holds" or "differs")
