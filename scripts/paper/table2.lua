#!/usr/bin/env vbix
-- Table 2 of the paper: the peak response control (%) of the TMD for an
-- accelerating vehicle (a = 1, 2, 3 m/s^2 from 80 km/h) on the beam with a
-- crack of CDR 0, 0.2 and 0.3 at 18 m: bridge midspan (q), vehicle body
-- (yb) and wheel (yw); displacement, velocity, acceleration. The paper's
-- values (read from its OCR, signs and digits partly uncertain) depend on
-- details it does not state, so we compare the pattern: displacement
-- reductions tiny, acceleration reductions the largest. Writes table2.csv
-- and table2.png (the acceleration controls against a, ours and the paper's).
local P = vbix.params{
	description = "Table 2: TMD peak control for accelerations 1, 2, 3 m/s^2 and CDR 0, 0.2, 0.3",
	{"fast", false, "", "no effect: 9 runs are quick"},
	{"plot", true, "", "write table2.png"},
}

local accs, cdrs = {1, 2, 3}, {0, 0.2, 0.3}
-- paper[quantity][a][object] = {CDR 0, 0.2, 0.3}
local paper = {
	disp = {
		{q = {-0.03495, -0.03337, -0.03868}, yb = {-0.03487, -0.08005, -0.04505}, yw = {-0.03488, -0.08006, -0.04507}},
		{q = {0.020872, -0.04636, -0.12765}, yb = {0.048473, -0.01318, -0.11434}, yw = {0.041586, -0.01979, -0.12078}},
		{q = {0.083108, -0.07235, -0.19001}, yb = {0.14439, -0.02612, -0.19487}, yw = {0.13082, -0.03269, -0.18879}},
	},
	vel = {
		{q = {0.066431, 0.91625, -0.22468}, yb = {-0.43848, 1.0212, 3.2005}, yw = {-0.16494, 1.1825, 2.8297}},
		{q = {0.20849, 2.9628, -3.9382}, yb = {-0.03361, -1.3731, 0.28146}, yw = {-0.08422, -1.5163, 0.048713}},
		{q = {-0.22374, 2.1191, 3.835}, yb = {0.79802, 1.3381, 1.0004}, yw = {0.5202, 0.53001, 1.1838}},
	},
	acc = {
		{q = {2.791, 12.121, 3.5986}, yb = {-0.20532, 2.7033, -2.1517}, yw = {0.10291, 0.99154, -2.0144}},
		{q = {5.244, 6.9331, 7.9307}, yb = {-0.26767, -2.9771, -1.6226}, yw = {-0.26836, -4.8739, 0.29795}},
		{q = {4.3636, 4.3588, 7.246}, yb = {-0.52783, 4.4511, -4.5453}, yw = {-0.49894, 3.8571, 6.5294}},
	},
}
local objects = {{"q", "bridge"}, {"yb", "body"}, {"yw", "wheel"}}
local quantities = {{"disp", "displacement"}, {"vel", "velocity"}, {"acc", "acceleration"}}

local rows = vbix.model():sweep({{"vehicle.a", accs}, {"crack.depth", cdrs}})
local ours = {} -- ours[quantity][a][object][cdr index]
for _, row in ipairs(rows) do
	assert(row.ok, row.error)
	local ia, ic
	for i, a in ipairs(accs) do if math.abs(row["vehicle.a"] - a) < 1e-9 then ia = i end end
	for i, c in ipairs(cdrs) do if math.abs(row["crack.depth"] - c) < 1e-9 then ic = i end end
	for _, q in ipairs(quantities) do
		ours[q[1]] = ours[q[1]] or {}
		ours[q[1]][ia] = ours[q[1]][ia] or {}
		for _, o in ipairs(objects) do
			ours[q[1]][ia][o[1]] = ours[q[1]][ia][o[1]] or {}
			ours[q[1]][ia][o[1]][ic] = row.control_pct.overall[o[2] .. "_" .. q[1]]
		end
	end
end

print("Table 2: peak response control (%) for an accelerating vehicle, crack at 18 m, TMD mu 3 %")
print("(each cell: vbix / paper)")
local csv, shown = {}, {}
local mean_abs = {}
for _, q in ipairs(quantities) do
	local sum_ours, sum_paper, n = 0, 0, 0
	for ia, a in ipairs(accs) do
		local line = {q[2], a}
		for _, o in ipairs(objects) do
			for ic, cdr in ipairs(cdrs) do
				local v, pv = ours[q[1]][ia][o[1]][ic], paper[q[1]][ia][o[1]][ic]
				line[#line + 1] = string.format("%.2f / %.2f", v, pv)
				csv[#csv + 1] = {q[2], o[2], a, cdr, v, pv}
				sum_ours, sum_paper, n = sum_ours + math.abs(v), sum_paper + math.abs(pv), n + 1
			end
		end
		shown[#shown + 1] = line
	end
	mean_abs[q[1]] = {sum_ours / n, sum_paper / n}
end
local header = {"response", "a (m/s^2)"}
for _, o in ipairs(objects) do
	for _, cdr in ipairs(cdrs) do header[#header + 1] = string.format("%s CDR %.1f", o[1], cdr) end
end
vbix.print_table(header, shown)
vbix.write_csv("table2.csv", {"quantity", "object", "a (m/s^2)", "CDR (-)", "control vbix (%)", "control paper (%)"}, csv)

if P.plot then
	local series = {}
	for _, o in ipairs{objects[1], objects[2]} do
		for ic, cdr in ipairs(cdrs) do
			local y, yp = {}, {}
			for ia = 1, #accs do
				y[ia] = ours.acc[ia][o[1]][ic]
				yp[ia] = paper.acc[ia][o[1]][ic]
			end
			series[#series + 1] = {x = accs, y = y, title = string.format("%s CDR %.1f vbix", o[2], cdr)}
			series[#series + 1] = {x = accs, y = yp, title = string.format("%s CDR %.1f paper", o[2], cdr)}
		end
	end
	vbix.plot{title = "Table 2: control of the peak accelerations vs vehicle acceleration",
		xlabel = "vehicle acceleration a (m/s^2)", ylabel = "peak acceleration control (%)", series = series,
		file = "table2.png"}
end

print()
vbix.print_table({"quantity", "mean |control| vbix (%)", "mean |control| paper (%)"}, {
	{"displacement", mean_abs.disp[1], mean_abs.disp[2]},
	{"velocity", mean_abs.vel[1], mean_abs.vel[2]},
	{"acceleration", mean_abs.acc[1], mean_abs.acc[2]},
}, {"%s", "%.3f", "%.3f"})
local holds = mean_abs.disp[1] < mean_abs.vel[1] and mean_abs.disp[1] < mean_abs.acc[1] and mean_abs.disp[1] < 1
print("paper: displacement reductions are tiny (below 0.2 %), acceleration reductions the largest.")
vbix.printf("vbix: displacement controls below 1 %% and smallest: %s; largest mean is %s",
	holds and "yes" or "no", mean_abs.acc[1] >= mean_abs.vel[1] and "acceleration (as in the paper)" or
	"velocity (the paper has acceleration)")
