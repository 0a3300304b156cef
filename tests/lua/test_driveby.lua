-- m:driveby{} and m:frf{}: the tables' shape, Den Hartog's equal peaks
-- through Lua, and option errors with the file and line.
local m = vbix.model{bridge = {zeta = 0}, tmd = {rule = "den_hartog", damping = "den_hartog"}}
local r = m:frf{from = 1.0, to = 1.6, points = 601}
local p = r.cases.intact_tmd.peaks
assert(#p == 2, "two TMD peaks, got " .. #p)
local ratio = p[2].receptance / p[1].receptance
assert(math.abs(ratio - 1) < 0.01, "equal peaks within 1 %: " .. ratio)
assert(#r.f == 601 and #r.cases.intact.receptance == 601, "one value per frequency")
local d = vbix.model{crack = {depth = 0.3}, vehicle = {v0 = 5}}:driveby{window = "rect", signals = true}
assert(d.record.window == "rect" and d.record.resolution > 0.1 and d.record.resolution < 0.12, "resolution v/L")
assert(#d.signals.t == d.record.samples, "the record's samples")
assert(d.damage.shift.mean < 0, "the crack lowers the identified frequency")
local ok, err = pcall(m.driveby, m, {pad = 0})
assert(not ok and err:find("option 'pad' must be an integer in 1..64"), err)
ok, err = pcall(m.frf, m, {load = 99})
assert(not ok and err:find("x_load = 99 m: must be on the span"), err)
print(string.format("lua driveby/frf ok: den hartog ratio %.5f", ratio))
