-- The vbix Lua API against independent references (closed forms, the
-- tuning formulas of docs/physics.md §5, the engine's own single runs), and its
-- argument errors. Runs sandboxed: vbix script tests/lua/test_api.lua
local failed, passed = 0, 0

local function check(cond, what)
	if cond then
		passed = passed + 1
	else
		failed = failed + 1
		print("FAIL " .. what)
	end
end

local function close(got, want, rel, what)
	local ok = type(got) == "number" and math.abs(got - want) <= rel * math.abs(want) + 1e-300
	check(ok, string.format("%s: got %s, want %.12g (rel %g)", what, tostring(got), want, rel))
end

local function fails_with(pattern, what, f, ...)
	local ok, msg = pcall(f, ...)
	check(not ok and string.find(tostring(msg), pattern) ~= nil,
		string.format("%s: expected an error matching '%s', got %s", what, pattern, tostring(msg)))
end

local g = 9.81

-- intact frequencies: omega_j = (j pi / L)^2 sqrt(E I / m)
local m = vbix.model{crack = {depth = 0}}
local L, E, I, rho, A = m:get("bridge.L"), m:get("bridge.E"), m:get("bridge.I"), m:get("bridge.rho"), m:get("bridge.A")
close(L, 45, 0, "bridge.L of the default preset")
local modes = m:modes()
check(#modes == 10, "10 modes by default")
for j = 1, #modes do
	local w = (j * math.pi / L) ^ 2 * math.sqrt(E * I / (rho * A))
	close(modes[j].omega, w, 1e-9, "intact omega_" .. j)
	close(modes[j].ratio, 1, 1e-12, "intact ratio_" .. j)
	close(modes[j].K, L / 2, 1e-9, "intact K_" .. j)
	close(m:frequencies()[j], w / (2 * math.pi), 1e-9, "frequencies()[" .. j .. "]")
end
close(modes[1].f_hz, 1.3089, 1e-4, "intact f1 (MODEL.md: 1.3089 Hz)")

-- intact mode shapes are sin(j pi x / L)
for _, x in ipairs{0, 7.3, 22.5, 40} do
	local phi, d1, d2 = m:shape(3, x)
	local k = 3 * math.pi / L
	close(phi + 2, math.sin(k * x) + 2, 1e-9, "Phi_3(" .. x .. ")")
	close(d1 + 10, k * math.cos(k * x) + 10, 1e-9, "Phi_3'(" .. x .. ")")
	close(d2 + 10, -k * k * math.sin(k * x) + 10, 1e-9, "Phi_3''(" .. x .. ")")
end
local xs, ys = m:shape_grid(1, 11)
check(#xs == 11 and #ys == 11, "shape_grid gives 11 points")
close(xs[11], L, 1e-12, "shape_grid ends at L")
close(ys[6], 1, 1e-9, "mode 1 is 1 at midspan")

-- a crack at midspan: theta = 2 cos b / (b (sin b - cos b tanh b)), b = lambda L / 2
local h = m:get("bridge.h")
local mc = m:with{crack = {depth = 0.3, x = "0.5L"}}
local b = mc:modes()[1].lambda * L / 2
local theta = 2 * math.cos(b) / (b * (math.sin(b) - math.cos(b) * math.tanh(b)))
close(theta, vbix.crack_theta("narkis_seed", 0.3, h, L), 1e-6, "midspan crack closed form")
check(mc:modes()[1].ratio < 1, "a crack lowers f1")
close(mc:modes()[2].ratio, 1, 1e-9, "a midspan crack leaves mode 2 alone (node)")

-- symmetry: a crack at a and at L - a
local ma, mb = m:with{["crack.depth"] = 0.25, ["crack.x"] = 12}, m:with{["crack.depth"] = 0.25, ["crack.x"] = L - 12}
for j = 1, 5 do
	close(ma:modes()[j].omega, mb:modes()[j].omega, 1e-9, "symmetric cracks, mode " .. j)
end

-- several cracks: each lowers f1 further
local m2 = m:with{crack = {{depth = 0.2, x = 10}, {depth = 0.2, x = 30}}}
close(m2:get("crack2.x"), 30, 0, "crack = {{...}, {...}} sets crack2.x")
close(m2:get("crack2.depth"), 0.2, 0, "crack2.depth")
local m1 = m:with{crack = {depth = 0.2, x = 10}}
check(m2:modes()[1].omega < m1:modes()[1].omega, "two cracks lower f1 more than one")

-- tuning rules (docs/physics.md §5.3, §5.4)
close(vbix.tune("ghosh_basu", 0.03, 0.03), 0.96915, 1e-5, "ghosh_basu nu at mu = zeta = 0.03")
close(vbix.tune("ghosh_basu_eq36", 0.02, 0.05), 1 - 0.02 - 2 * 0.05 ^ 2, 1e-12, "eq. 36")
close(vbix.tune("den_hartog", 0.01, 0), 1 / 1.01, 1e-12, "den_hartog nu")
close(vbix.tune("warburton_white_noise", 0.02, 0), math.sqrt(1.01) / 1.02, 1e-12, "warburton nu")
close(vbix.tmd_damping("sqrt_mu_half", 0.03), math.sqrt(0.03) / 2, 1e-12, "sqrt_mu_half")
close(vbix.tmd_damping("den_hartog", 0.02), math.sqrt(3 * 0.02 / (8 * 1.02)), 1e-12, "den_hartog zeta")

-- the TMD of the paper's case: mass against the intact modal mass m L / 2
local t = m:tmds()
check(#t == 1, "one TMD")
local mz = 0.03 * rho * A * L / 2
close(t[1].mass, mz, 1e-12, "TMD mass = mu m L / 2")
close(t[1].x, L / 2, 1e-12, "TMD at midspan")
local wz = vbix.tune("ghosh_basu", 0.03, 0.03) * modes[1].omega
close(t[1].k, mz * wz ^ 2, 1e-9, "TMD stiffness")
close(t[1].c, 2 * math.sqrt(0.03) / 2 * mz * wz, 1e-9, "TMD damping")
-- re-tuned to the cracked beam: nu_m = nu * omega_d / omega_u (Table 3)
local mr = m:with{crack = {depth = 0.35}, tmd = {tune_to = "damaged"}}
close(mr:tmds()[1].f_hz / modes[1].f_hz, 0.9226, 1e-4, "Table 3, L = 45 m, CDR 0.35")
-- two TMDs share the mass
local mt = m:with{tmd = {count = 2, x = "0.4L"}, tmd2 = {x = "0.6L"}}
local tt = mt:tmds()
check(#tt == 2, "two TMDs")
close(tt[1].mass + tt[2].mass, mz, 1e-9, "two TMDs share the mass")
close(tt[2].x, 0.6 * L, 1e-12, "tmd2.x = 0.6L")

-- kinematics and the static deflection
local k = m:kinematics()
close(k.t_exit, L / (80 / 3.6), 1e-12, "t_exit = L / v0")
check(k.stopped == false, "not stopped")
close(m:weight(), 40000 * g, 1e-12, "P = (mb + mw) g")
close(m:static_deflection(), 40000 * g * L ^ 3 / (48 * E * I), 1e-12, "P L^3 / (48 E I)")

-- a run: peaks, the history agrees with them, control is 100 (no - with) / no
local r = m:run{history = true}
local no, with = r.cases.no_tmd.overall, r.cases.tmd.overall
close(no.bridge_disp, 0.01406, 2e-3, "intact peak midspan deflection (MODEL.md: 14.06 mm)")
close(no.body_acc, 0.420, 2e-3, "intact peak body acceleration (MODEL.md: 0.420 m/s^2)")
close(no.wheel_acc, 0.237, 3e-3, "intact peak wheel acceleration (MODEL.md: 0.237 m/s^2)")
for _, q in ipairs{"bridge_disp", "bridge_acc", "body_acc", "wheel_vel"} do
	close(r.control_pct.overall[q], 100 * (no[q] - with[q]) / no[q], 1e-9, "control_pct." .. q)
	local hist, peak = r.history.no_tmd[q], 0
	for i = 1, #hist do peak = math.max(peak, math.abs(hist[i])) end
	-- the peak is the largest sample, or the top between samples that the
	-- engine refines (on the middles of the steps around it), a little
	-- above: within 1 - cos(pi / 12) = 3.4 % at 12 samples per period of
	-- mode 5, much less for these smooth peaks
	check(no[q] >= peak * (1 - 1e-12) and no[q] <= peak * (1 + 1e-2),
	      ("history peak of %s: %.12g, largest sample %.12g"):format(q, no[q], peak))
end
close(r.daf, r.cases.no_tmd.passage.bridge_disp / r.static_deflection, 1e-12, "daf")
local H = r.history.no_tmd
check(H.units.t == "s" and H.units.bridge_disp == "m", "history units")
check(H.columns[1] == "t" and #H.t == H.n, "history columns")
-- the sum of the mode contributions is the displacement
local i = math.floor(H.n / 2)
local sum = 0
for j = 1, 10 do sum = sum + H["mode" .. j .. "_disp"][i] end
close(sum, H.bridge_disp[i], 1e-9, "sum of mode contributions")
close(r.normalised.no_tmd.bridge_disp, 1, 1e-12, "normalised: the intact case over itself")
local rc3 = mc:run()
local intact_peak = mc:with{crack = {depth = 0}}:simulate{tmd = false}.overall
close(rc3.normalised.no_tmd.body_acc, rc3.cases.no_tmd.overall.body_acc / intact_peak.body_acc, 1e-12,
	"normalised: cracked over intact, no TMD")
close(rc3.normalised.tmd.bridge_acc, rc3.cases.tmd.overall.bridge_acc / intact_peak.bridge_acc, 1e-12,
	"normalised: cracked with TMD over intact without")
local coarse = m:run{history = true, every = 10}
check(coarse.history.no_tmd.n == math.ceil(H.n / 10), "every = 10 keeps every 10th row")
local sim = m:simulate{tmd = false}
close(sim.overall.bridge_disp, no.bridge_disp, 1e-12, "simulate{tmd = false} = run's no_tmd")

-- a sweep: grid order (first axis slowest) and the same numbers as single runs
local rows = m:sweep({{"crack.depth", {0, 0.2}}, {"vehicle.v0", "60km/h:100km/h:20km/h"}})
check(#rows == 6, "2 x 3 sweep rows")
local want_v = {60, 80, 100, 60, 80, 100}
for n, row in ipairs(rows) do
	close(row["vehicle.v0"], want_v[n] / 3.6, 1e-12, "row " .. n .. " speed")
	close(row["crack.depth"], n <= 3 and 0 or 0.2, 0, "row " .. n .. " depth")
	check(row.ok, "row " .. n .. " ok")
	local single = m:with{["crack.depth"] = row["crack.depth"], ["vehicle.v0"] = row["vehicle.v0"]}:run()
	close(row.control_pct.overall.bridge_acc, single.control_pct.overall.bridge_acc, 1e-12, "row " .. n .. " = single run")
end
local rows2 = vbix.sweep(m, {["tmd.rule"] = {"den_hartog", "ghosh_basu"}})
check(#rows2 == 2 and rows2[1]["tmd.rule"] == "den_hartog", "sweep over a choice, map form")

-- m:sweep(axes, {stats = KEY}): rows.stats against a reduction of the same
-- rows written here (mean, sample sd with n - 1, type-7 p95), failed rows
-- counted and left out, argument errors
do
	-- the reference: mean, sd (n - 1), p95 = x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]), h = 0.95 (n - 1)
	local function reference(x)
		table.sort(x)
		local n, s = #x, 0
		for _, v in ipairs(x) do s = s + v end
		local mean, ss = s / n, 0
		for _, v in ipairs(x) do ss = ss + (v - mean) ^ 2 end
		local h = 0.95 * (n - 1)
		local lo = math.floor(h)
		local p95 = x[lo + 1] + (h - lo) * ((x[lo + 2] or x[lo + 1]) - x[lo + 1])
		return n, mean, math.sqrt(ss / (n - 1)), p95
	end

	local m = vbix.model({["sim.modes"] = 3, ["crack.depth"] = 0.2})
	local rows = m:sweep({{"crack.x", {18, 50}}, {"vehicle.v0", {20, 22.5, 25, 27.5, 30}}}, {stats = "vehicle.v0"})
	local st = rows.stats
	check(#rows == 10, "the rows are still there")
	check(st and st.axis == "vehicle.v0" and st.rows == 10 and st.failed == 5,
		"stats: axis, 10 rows, 5 failed (the crack outside the span)")
	check(#st.groups == 2, "two groups (crack.x = 18, 50)")
	local g1, g2 = st.groups[1], st.groups[2]
	check(g1["crack.x"] == 18 and g1["vehicle.v0"] == nil and g1.rows == 5 and g1.failed == 0, "group 1: x = 18, 5 rows")
	check(g2["crack.x"] == 50 and g2.rows == 5 and g2.failed == 5 and #g2.failures == 5, "group 2: every row failed")
	check(g2.failures[1]["vehicle.v0"] == 20 and g2.failures[1].error:find("strictly inside the span"),
		"group 2: the failures name their v0 and the error")
	check(g2.no_tmd == nil, "group 2: nothing reduced")

	-- each quantity against the Lua reduction of the same rows
	local function values(get)
		local x = {}
		for _, r in ipairs(rows) do
			if r.ok and r["crack.x"] == 18 then x[#x + 1] = get(r) end
		end
		return x
	end
	local cases = {
		{"no_tmd.passage.bridge_acc", function(s) return s.no_tmd.passage.bridge_acc end,
			function(r) return r.cases.no_tmd.passage.bridge_acc end, "m/s^2"},
		{"tmd.free.bridge_disp", function(s) return s.tmd.free.bridge_disp end,
			function(r) return r.cases.tmd.free.bridge_disp end, "m"},
		{"control_pct.overall.bridge_acc", function(s) return s.control_pct.overall.bridge_acc end,
			function(r) return r.control_pct.overall.bridge_acc end, "%"},
		{"no_tmd.min_contact_force", function(s) return s.no_tmd.min_contact_force end,
			function(r) return r.cases.no_tmd.min_contact_force end, "N"},
		{"tmd.max_stroke[1]", function(s) return s.tmd.max_stroke[1] end,
			function(r) return r.cases.tmd.max_stroke[1] end, "m"},
	}
	for _, c in ipairs(cases) do
		local s = c[2](g1)
		local n, mean, sd, p95 = reference(values(c[3]))
		check(s.n == n and n == 5, c[1] .. ": n = 5")
		close(s.mean, mean, 1e-12, c[1] .. " mean")
		close(s.sd, sd, 1e-9, c[1] .. " sd")
		close(s.p95, p95, 1e-12, c[1] .. " p95")
		local x = values(c[3])
		table.sort(x)
		check(s.min == x[1] and s.max == x[#x] and s.min < s.max, c[1] .. " min and max")
		check(s.unit == c[4], c[1] .. " unit " .. tostring(s.unit))
	end

	-- without stats, no field; errors
	check(m:sweep({{"vehicle.v0", {20, 25}}}).stats == nil, "no stats unless asked")
	local ok, msg = pcall(m.sweep, m, {{"vehicle.v0", {20, 25}}}, {stats = true})
	check(not ok and tostring(msg):find("road.seed is not an axis of the sweep %(its axes: vehicle.v0%)"),
		"stats = true without road.seed: " .. tostring(msg))
	ok, msg = pcall(m.sweep, m, {{"vehicle.v0", {20, 25}}}, {stats = 3})
	check(not ok and tostring(msg):find("stats must be an axis key or true"), "stats = 3: " .. tostring(msg))
end

-- m:set rebuilds; a bad value leaves the model unchanged
local ms = vbix.model("pakrashi15")
close(ms:get("bridge.L"), 15, 0, "preset pakrashi15")
close(ms:get("crack.x"), 6, 1e-12, "pakrashi15 crack at 0.4 L")
ms:set("bridge.L", 20)
close(ms:modes()[1].omega, (math.pi / 20) ^ 2 * math.sqrt(E * I / (rho * A)), 1e-9, "set rebuilds the modes")
fails_with("bridge.L", "set to a negative span", ms.set, ms, "bridge.L", -1)
close(ms:get("bridge.L"), 20, 0, "a failed set leaves the model")
check(ms:get("sim.convective") == false and ms:get("crack.model") == "narkis_seed", "booleans and choices")
ms:set{vehicle = {v0 = "100km/h"}, sim = {convective = true}}
close(ms:get("vehicle.v0"), 100 / 3.6, 1e-12, "set{...} with units")
check(ms:get("sim.convective") == true, "set a boolean")

-- argument errors name the function and the argument
fails_with("bad argument #1 to '[%w.]*model'", "vbix.model(42)", vbix.model, 42)
fails_with("unknown parameter 'bridge.LL'.*bridge.L", "unknown key", vbix.model, {["bridge.LL"] = 1})
fails_with("unknown preset 'nope'.*pakrashi", "unknown preset", vbix.model, "nope")
fails_with("crack.depth.*allowed", "crack depth 1", vbix.model, {["crack.depth"] = 1})
fails_with("bad argument #1 to 'shape'.*modes 1..10", "mode out of range", function() return m:shape(11, 1) end)
fails_with("bad argument #2 to 'shape'.*off the span", "x off the span", function() return m:shape(1, 50) end)
fails_with("bad argument #1 to 'shape_grid'.*number expected", "mode not a number", function() return m:shape_grid("x") end)
fails_with("calling 'run' on bad self.*vbix.model expected", "method on a non-model", function()
	local run = m.run
	local fake = {run = run}
	return fake:run()
end)
fails_with("bad argument #1 to '[%w.]*tune'.*invalid option", "unknown rule", vbix.tune, "nope", 0.03, 0.03)
fails_with("bad argument #2 to '[%w.]*tune'.*number expected", "mu not a number", vbix.tune, "den_hartog", "x", 0)
fails_with("unknown parameter 'vehicle.speed'", "unknown sweep key", m.sweep, m, {{"vehicle.speed", {1}}})
fails_with("option 'every'", "bad option", m.run, m, {every = 0})
fails_with("series", "plot without series", vbix.plot, {title = "x"})

-- to-be-closed models free the engine model at once; using one afterwards is an error
local kept
do
	local mc <close> = vbix.model()
	kept = mc
	check(#mc:modes() == 10, "a <close> model works in its block")
end
fails_with("the model was closed", "a closed model", function() return kept:modes() end)
check(tostring(kept) == "vbix.model (closed)", "tostring of a closed model")
check(getmetatable(m) == false, "the metatable is protected")

-- output paths: relative, under the output directory, known extensions
fails_with("absolute paths are not allowed", "absolute path", vbix.write_csv, "/tmp/x.csv", {"a"}, {})
fails_with("'%.%.'", "dot-dot", vbix.write_csv, "../x.csv", {"a"}, {})
fails_with("hidden", "hidden file", vbix.write_text, ".bashrc.txt", "x")
fails_with("only %.csv", "extension", vbix.write_text, "run.sh", "echo")
fails_with("rows%[1%] has 1 values for 2 columns", "ragged csv", vbix.write_csv, "x.csv", {"a", "b"}, {{1}})

-- the sandbox
fails_with("'io' is not available in the sandbox", "no io", function() return io.open("/etc/passwd") end)
fails_with("'os' is not available in the sandbox", "no os", function() return os.execute("true") end)
local f, msg = load("\27Lua")
check(f == nil and string.find(msg, "binary") ~= nil, "load refuses binary chunks: " .. tostring(msg))
fails_with("binary chunks are not allowed", "load mode b", load, "x", "x", "b")
check(load("return 1 + 1")() == 2, "text chunks load")
for _, name in ipairs{"dofile", "loadfile", "require", "package", "debug"} do
	check(not pcall(function() return _G[name] end) and rawget(_G, name) == nil, "no " .. name)
end
check(vbix.trusted == false, "vbix.trusted is false")

-- JSON and helpers
check(vbix.json({b = {1, 2.5, "x"}, a = true, c = "q\""}) == '{"a": true, "b": [1, 2.5, "x"], "c": "q\\""}', "vbix.json")
close(vbix.quantity("80km/h", "m/s"), 80 / 3.6, 1e-12, "vbix.quantity")
local found = false
for _, e in ipairs(vbix.registry()) do
	if e.key == "bridge.L" then found = e.unit == "m" end
end
check(found, "registry lists bridge.L in m")
local has = {}
for _, n in ipairs(vbix.presets()) do has[n] = true end
check(has.pakrashi and has.pakrashi15, "presets listed")

-- m:envelope(): a slow constant force gives the influence lines' extremes,
-- P x (L - x) / L and P (L - x) / L (sim.envelope points, both ends)
do
	local mf = vbix.model{["vehicle.model"] = "force", ["vehicle.v0"] = 1, ["tmd.count"] = 0,
		["sim.envelope"] = 11, ["sim.t_free"] = 0}
	local e, P, Lf = mf:envelope(), mf:weight(), mf:get("bridge.L")
	check(e.tmd == nil and e.no_tmd.n == 11 and #e.no_tmd.x == 11, "envelope: 11 points, no TMD case")
	check(e.no_tmd.units.M_max == "N m" and e.no_tmd.units.V_min == "N", "envelope units")
	close(e.no_tmd.x[11], Lf, 1e-15, "envelope ends at L")
	for i = 2, 10 do
		local x = e.no_tmd.x[i]
		close(e.no_tmd.M_max[i], P * x * (Lf - x) / Lf, 1e-2, "envelope M_max at " .. x)
		close(e.no_tmd.V_max[i], P * (Lf - x) / Lf, 1e-2, "envelope V_max at " .. x)
	end
	local et = vbix.model():envelope()
	check(et.tmd ~= nil and #et.tmd.M_min == 41, "envelope: the TMD case, 41 points by default")
end

-- a preset given as a path, with nested arrays for several cracks and TMDs
if arg[1] then
	local mn = vbix.model(arg[1] .. "/nested.lua")
	close(mn:get("crack2.x"), 0.8 * 45, 1e-12, "nested preset: crack2.x = 0.8L")
	close(mn:get("crack2.depth"), 0.1, 0, "nested preset: crack2.depth")
	close(mn:get("crack.x"), 10, 0, "nested preset: crack.x")
	local tn = mn:tmds()
	check(#tn == 2, "nested preset: two TMDs")
	close(tn[2].x, 0.25 * 45, 1e-12, "nested preset: tmd2.x = 0.25L")
end

print(string.format("%d passed, %d failed", passed, failed))
if failed > 0 then error(failed .. " checks failed") end
