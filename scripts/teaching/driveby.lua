#!/usr/bin/env vbix
-- Teaching: can a passing vehicle tell the bridge is cracked? The quarter
-- car drives over the beam; the contact-point response u_c, recovered from
-- its body and wheel accelerations alone, is searched for the bridge's peak
-- (docs/physics.md, drive-by). Healthy and cracked beams are driven on the
-- same road; over road seeds the change of the identified frequency has a
-- mean and a spread. A slow vehicle measures longer (resolution 1/T = v/L)
-- and a smooth road leaves the bridge's peak alone; roughness excites the
-- vehicle and hides a small shift. Writes driveby.csv and driveby_spectra.png.
local P = vbix.params{
	description = "Can a passing vehicle tell the bridge is cracked? Drive-by frequency shift vs speed and road",
	{"cdr", 0.35, "", "crack depth ratio of the damaged beam", min = 0.01, max = 0.9},
	{"speeds", "5,10,20", "m/s", "vehicle speeds, comma separated"},
	{"classes", "none,A,B", "", "ISO 8608 road classes (none = smooth), comma separated"},
	{"seeds", 10, "", "road profiles per rough case", min = 2, max = 1000},
	{"fast", false, "", "two speeds, two classes, 3 seeds"},
}

local function list(text)
	local out = {}
	for item in text:gmatch("[^,%s]+") do out[#out + 1] = item end
	return out
end
local speeds = P.fast and {10, 20} or list(P.speeds)
local classes = P.fast and {"none", "A"} or list(P.classes)
local seeds = P.fast and 3 or math.tointeger(P.seeds) or error("seeds must be an integer")

local base = vbix.model{crack = {depth = P.cdr}, tmd = {count = 0}}
local f_u, f_d = base:modes()[1].omega_intact / (2 * math.pi), base:modes()[1].f_hz
vbix.printf("Bridge f1: intact %.4f Hz, cracked (CDR %.2f) %.4f Hz: a modal shift of %.4f Hz (%.2f %%).",
	f_u, P.cdr, f_d, f_d - f_u, 100 * (f_d - f_u) / f_u)
print("For each speed and road: the identified frequency (highest peak of the contact-point acceleration")
print("near f1) on the healthy and the cracked beam on the same road, their shift over the seeds, and")
print("whether the drop stands out of the spread (|mean| > 2 sd).")

local rows, spectra = {}, nil
for _, v in ipairs(speeds) do
	for _, cls in ipairs(classes) do
		local m = base:with{vehicle = {v0 = tonumber(v)}, road = {class = cls}}
		local d = m:driveby{seeds = cls == "none" and 1 or seeds}
		local g = d.damage
		rows[#rows + 1] = {tonumber(v), cls, g.nseeds, d.record.duration, d.record.resolution, g.healthy.mean,
			g.damaged.mean, g.shift.mean, g.shift.sd or 0, g.detectable and "yes" or "no"}
		if not spectra and cls == "none" then spectra = {v = v, d = d} end
	end
end
vbix.print_table({"v (m/s)", "road", "seeds", "T (s)", "res (Hz)", "healthy (Hz)", "cracked (Hz)", "shift (Hz)",
	"sd (Hz)", "detectable"}, rows, {"%.3g", "%s", "%d", "%.2f", "%.3f", "%.4f", "%.4f", "%.4f", "%.4f", "%s"})
print("The heavy vehicle lowers the frequency it sees (it adds mass), but equally on both beams: the shift is")
print("what tells. A drop far below the resolution can still be seen on a smooth road by peak interpolation;")
print("on a rough road the vehicle's own response swamps it unless the crack is deep or the vehicle slow.")

vbix.write_csv("driveby.csv", {"v (m/s)", "road class", "seeds", "record (s)", "resolution (Hz)",
	"healthy mean (Hz)", "cracked mean (Hz)", "shift mean (Hz)", "shift sd (Hz)", "detectable"}, rows)
if spectra then
	local s = spectra.d.spectra
	vbix.plot{title = string.format("Drive-by spectra at %s m/s, smooth road (cracked beam)", spectra.v),
		xlabel = "frequency (Hz)", ylabel = "amplitude (m/s^2)", file = "driveby_spectra.png",
		series = {{x = s.f, y = s.body_acc, title = "body acceleration"},
			{x = s.f, y = s.contact_acc, title = "contact-point acceleration"}}}
end
