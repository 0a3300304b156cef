-- every = N decimates in the engine: the decimated history fits a memory cap
-- the full one does not (run with --max-memory 4), rows are steps 0, N, 2N...
-- (a step of 0.25 ms, so that the full history needs more than 4 MiB)
local m = vbix.model{["sim.dt"] = 2.5e-4}
local ok, e = pcall(m.run, m, {history = true})
assert(not ok and e:find("the time history needs %d+ bytes"), "the full history is refused: " .. tostring(e))
local h = m:run{history = true, every = 10}.history.no_tmd
local steps = math.floor(m:kinematics().t_total / m:dt() + 0.5)
assert(h.n == steps // 10 + 1, ("rows %d for %d steps"):format(h.n, steps))
assert(h.t[1] == 0 and math.abs(h.t[2] - 10 * m:dt()) < 1e-12, "rows 10 steps apart")
print("decimated", h.n)
