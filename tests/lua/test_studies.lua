-- The study scenarios (scripts/studies/) against references of their own.
-- Trusted (it runs vbix and reads files):
--   vbix script --trust tests/lua/test_studies.lua -- VBIX_BINARY SCRIPTS_DIR TESTS_LUA_DIR WORK_DIR [PART]
-- PART = classes | truck5 | envelope | retune (default all).
local vbix_bin, scripts, here, work, part = arg[1], arg[2], arg[3], arg[4], arg[5]
assert(vbix_bin and scripts and here and work, "usage: test_studies.lua -- VBIX SCRIPTS TESTS_LUA WORK [PART]")
local json = dofile(here .. "/json.lua")
local sh = dofile(here .. "/shell.lua").run
local failed, passed = 0, 0

local function check(cond, what)
	if cond then passed = passed + 1 else failed = failed + 1; print("FAIL " .. what) end
end
local function near(a, b, rel, what)
	local ok = type(a) == "number" and type(b) == "number" and math.abs(a - b) <= rel * math.abs(b) + 1e-300
	check(ok, string.format("%s: %.10g, expected %.10g (rel %g)", what, tonumber(a) or 0 / 0, tonumber(b) or 0 / 0, rel))
end
local function run(cmd)
	local out, code = sh(cmd)
	check(code == 0, cmd .. " exits 0 (" .. code .. "): " .. out:sub(1, 400))
	return out
end
-- a CSV file of plain fields (no quotes): header, rows of strings/numbers
local function read_csv(path)
	local f = assert(io.open(path))
	local header, rows = nil, {}
	for line in f:lines() do
		local t = {}
		for field in (line .. ","):gmatch("([^,]*),") do t[#t + 1] = tonumber(field) or field end
		if header then rows[#rows + 1] = t else header = t end
	end
	f:close()
	return header, rows
end

-- the paper's case (Table 1): 40 t, L = 45 m, E I = 35 GPa x 1.5 m^4
local W, L, EI = 40000 * 9.81, 45, 35e9 * 1.5
local out = work .. "/studies"

-- (a) roughness classes: the script's own statistics (Lua) equal those of
-- `vbix sweep --stats` (C) for the same grid; the DAF's static deflection is
-- W L^3 / 48 E I; ISO 8608 classes step Gd by 4, the road amplitude by 2,
-- so the mean acceleration grows about 4x from class C to E.
if not part or part == "classes" then
	local seeds, classes = 5, {"A", "C", "E"}
	run(string.format("%s script %s/studies/roughness_classes.lua --set seeds=%d --set classes=%s --out-dir %s",
		vbix_bin, scripts, seeds, table.concat(classes, ","), out))
	local _, mine = read_csv(out .. "/roughness_classes.csv")
	local stats_csv = work .. "/studies_classes_stats.csv"
	run(string.format("%s sweep pakrashi --vary road.class=%s --vary road.seed=1:%d:1 --stats --csv %s", vbix_bin,
		table.concat(classes, ","), seeds, stats_csv))
	local _, st = read_csv(stats_csv)
	local cli = {} -- cli[class number][quantity] = {mean, p95}
	for _, r in ipairs(st) do
		cli[r[1]] = cli[r[1]] or {}
		cli[r[1]][r[2]] = {mean = r[5], p95 = r[7], n = r[4]}
	end
	local w_static = W * L ^ 3 / (48 * EI)
	check(#mine == #classes, "one line per class")
	for i, c in ipairs(classes) do
		local r, q = mine[i], cli[i == 1 and 1 or (i == 2 and 3 or 5)]
		check(r and r[1] == c and r[2] == seeds, c .. ": class and seed count")
		if r and q then
			local cols = {{3, "no_tmd.overall.bridge_acc", 1}, {5, "tmd.overall.bridge_acc", 1},
				{7, "no_tmd.passage.bridge_disp", 1 / w_static}, {9, "control_pct.overall.bridge_acc", 1}}
			for _, col in ipairs(cols) do
				local s = q[col[2]]
				check(s and s.n == seeds, c .. " " .. col[2] .. ": n")
				if s then
					near(r[col[1]], s.mean * col[3], 1e-7, c .. " " .. col[2] .. " mean")
					near(r[col[1] + 1], s.p95 * col[3], 1e-7, c .. " " .. col[2] .. " p95")
				end
			end
		end
	end
	if mine[2] and mine[3] then
		local ratio = mine[3][3] / mine[2][3]
		check(ratio > 3.5 and ratio < 4.5, string.format("mean acceleration E / C = %.3f, about 4", ratio))
	end
end

-- (b) the five-axle truck: static axle loads add up to its weight; the
-- static moment at midspan is the largest influence-line sum of the axle
-- loads (computed here), the same for the cracked beam (a simply supported
-- beam is statically determinate); the peaks equal `vbix run --json`.
if not part or part == "truck5" then
	run(string.format("%s script %s/studies/truck5_crack.lua --out-dir %s", vbix_bin, scripts, out))
	local _, beams = read_csv(out .. "/truck5_crack.csv")
	local _, axles = read_csv(out .. "/truck5_crack_axles.csv")
	check(#beams == 4 and #axles == 5, "four beam/case lines, five axles")
	local sum = 0
	for _, a in ipairs(axles) do sum = sum + a[3] * 1e3 end
	near(sum, W, 1e-9, "static axle loads add up to 40 t g")
	-- influence line of the midspan moment: a (L - a) / L ... = a/2 for a <= L/2
	local function il(a) return (a < 0 or a > L) and 0 or math.min(a, L - a) / 2 end
	local best = 0
	for i = 0, 200000 do -- axle 1 from 0 to L + 12.8 m, and every axle exactly at midspan
		local cands = {i * (L + 12.8) / 200000}
		if i < #axles then cands[2] = L / 2 + axles[i + 1][2] end
		for _, x1 in ipairs(cands) do
			local mm = 0
			for _, a in ipairs(axles) do mm = mm + a[3] * 1e3 * il(x1 - a[2]) end
			best = math.max(best, mm)
		end
	end
	for _, b in ipairs(beams) do near(b[7] * 1e3, best, 2e-4, b[1] .. " " .. b[2] .. ": static moment, influence lines") end
	for k, depth in ipairs{0, 0.35} do
		local cli = json.decode(run(string.format("%s run truck5_vbi2d --set crack.depth=%g --json", vbix_bin, depth)))
		for j, case in ipairs{"no_tmd", "tmd"} do
			local r, c = beams[2 * (k - 1) + j], cli.cases[case]
			near(r[3] / 1e3, c.overall.bridge_disp, 1e-8, case .. " CDR " .. depth .. " bridge_disp")
			near(r[4], c.overall.bridge_acc, 1e-8, case .. " CDR " .. depth .. " bridge_acc")
			near(r[5] * 1e3, c.overall.moment, 1e-8, case .. " CDR " .. depth .. " moment")
			near(r[6] * 1e3, c.overall.shear, 1e-8, case .. " CDR " .. depth .. " shear")
			near(r[8], c.moment_daf, 1e-8, case .. " CDR " .. depth .. " moment_daf")
			if depth > 0 then near(r[9] * 1e3, c.crack_moment[1], 1e-8, case .. " crack moment") end
			for a = 1, 5 do
				near(axles[a][3 + 2 * (k - 1) + j] * 1e3, c.axle_min_force[a], 1e-8, case .. " axle " .. a .. " min force")
			end
		end
	end
end

-- (c) the envelope: its midspan maximum is the run's peak moment at
-- sim.x_obs (midspan); the moment vanishes at the supports; a 40 t force
-- crawling at 2 km/h gives the static envelopes W x (L - x) / L,
-- W (L - x) / L and -W x / L.
if not part or part == "envelope" then
	run(string.format("%s script %s/studies/moment_envelope.lua --out-dir %s", vbix_bin, scripts, out))
	local _, e = read_csv(out .. "/moment_envelope.csv")
	check(#e == 41, "41 envelope points")
	local cli = json.decode(run(vbix_bin .. " run pakrashi --json"))
	near(e[21][1], L / 2, 1e-12, "point 21 is midspan")
	near(e[21][2], cli.cases.no_tmd.overall.moment, 1e-8, "midspan M_max no TMD = peak moment of the run")
	near(e[21][4], cli.cases.tmd.overall.moment, 1e-8, "midspan M_max TMD = peak moment of the run")
	for _, i in ipairs{1, #e} do
		for c = 2, 5 do check(math.abs(e[i][c]) < 1e-6 * W * L, string.format("moment %d at x = %g m is 0", c, e[i][1])) end
	end
	-- the sandbox reads preset files under the output directory: copy it there
	sh("mkdir -p " .. out .. "/slow && cp " .. here .. "/studies/slow_force.lua " .. out .. "/slow/")
	run(string.format("%s script %s/studies/moment_envelope.lua --set preset=%s/slow/slow_force.lua --set points=11 --out-dir %s/slow",
		vbix_bin, scripts, out, out))
	local _, s = read_csv(out .. "/slow/moment_envelope.csv")
	check(#s == 11, "11 envelope points")
	local worst = {0, 0, 0}
	for _, r in ipairs(s) do
		local x = r[1]
		for c = 0, 1 do -- no TMD, TMD
			worst[1] = math.max(worst[1], math.abs(r[2 + 2 * c] - W * x * (L - x) / L) / (W * L / 4))
			if x < L then worst[2] = math.max(worst[2], math.abs(r[6 + 2 * c] - W * (L - x) / L) / W) end
			if x > 0 then worst[3] = math.max(worst[3], math.abs(r[7 + 2 * c] + W * x / L) / W) end
		end
	end
	vbix.printf("slow force: worst |M_max - W x (L-x)/L| %.2e W L/4, |V_max - W (L-x)/L| %.2e W, |V_min + W x/L| %.2e W",
		worst[1], worst[2], worst[3])
	check(worst[1] < 1e-3, "M_max is the static envelope within 0.1 % of W L / 4")
	check(worst[2] < 1e-3 and worst[3] < 1e-3, "V_max, V_min are the static envelopes within 0.1 % of W")
end

if not part or part == "retune" then
	-- modal: f_d is the cracked beam's f1 (vbix modes), the re-tuned TMD
	-- the one tmd.tune_to = damaged designs (vbix run)
	run(string.format("%s script %s/studies/retune.lua --set fast=true --set identify=modal --out-dir %s/modal",
		vbix_bin, scripts, out))
	local _, r = read_csv(out .. "/modal/retune.csv")
	check(#r == 3, "3 depths")
	local md = json.decode(run(vbix_bin .. " modes --set sim.modes=3 --set crack.depth=0.35 --json"))
	local tt = json.decode(run(vbix_bin .. " run --set sim.modes=3 --set crack.depth=0.35 --set tmd.tune_to=damaged --json"))
	near(r[3][2], md.modes[1].f_hz, 1e-4, "modal f_d at CDR 0.35 = vbix modes f1")
	near(r[3][4], tt.tmd[1].f_hz, 1e-4, "re-tuned TMD f = tmd.tune_to=damaged's")
	-- drive-by: no shift on the intact beam, a drop on the cracked one of
	-- the modal shift's sign and order (§13.1: about half at 5 m/s)
	run(string.format("%s script %s/studies/retune.lua --set fast=true --out-dir %s/driveby", vbix_bin, scripts, out))
	local _, d = read_csv(out .. "/driveby/retune.csv")
	near(d[1][2], r[1][2], 1e-9, "identified f_d at CDR 0 = the intact f1")
	local shift, modal = d[3][2] - d[1][2], r[3][2] - r[1][2]
	vbix.printf("retune: drive-by shift %.4f Hz, modal %.4f Hz at CDR 0.35", shift, modal)
	check(shift < 0 and shift > 1.5 * modal and shift < 0.2 * modal, "drive-by shift between 0.2 and 1.5 x the modal")
end

vbix.printf("%d checks passed, %d failed", passed, failed)
if failed > 0 then error(failed .. " checks failed", 0) end
