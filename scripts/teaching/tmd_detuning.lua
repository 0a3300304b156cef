#!/usr/bin/env vbix
-- Teaching: a TMD detunes as the crack grows, and re-tuning recovers part
-- of what it loses. The TMD is designed for the intact beam (nu omega_1);
-- a crack lowers omega_1, so the damper ends up tuned too high. Re-tuning
-- (tmd.tune_to = damaged) sets it to nu omega_1 of the cracked beam.
-- Compares the peak control, averaged over a range of speeds, for both.
-- Writes tmd_detuning.csv and tmd_detuning.png.
local P = vbix.params{
	description = "TMD detuning as a crack grows, and how much re-tuning to the cracked beam recovers",
	{"x", 18.0, "m", "crack location", min = 0},
	{"response", "bridge_acc", "", "peak used for the control", choices = {"bridge_disp", "bridge_vel",
		"bridge_acc", "body_disp", "body_vel", "body_acc", "wheel_acc"}},
	{"fast", false, "", "fewer crack depths and speeds"},
}

local cdrs = P.fast and {0, 0.2, 0.35} or vbix.range(0, 0.35, 0.05)
local speeds = P.fast and {"60km/h", "100km/h"} or {"40km/h", "60km/h", "80km/h", "100km/h", "120km/h"}
local base = vbix.model()
local f1u = base:with{crack = {depth = 0}}:modes()[1].f_hz

local function mean_control(tune_to)
	local rows = base:with{tmd = {tune_to = tune_to}, crack = {x = P.x}}:sweep({{"crack.depth", cdrs},
		{"vehicle.v0", speeds}})
	local out = {}
	for ic = 1, #cdrs do
		local s = 0
		for iv = 1, #speeds do
			local row = rows[(ic - 1) * #speeds + iv]
			assert(row.ok, row.error)
			s = s + row.control_pct.overall[P.response]
		end
		out[ic] = s / #speeds
	end
	return out
end
local intact, retuned = mean_control("intact"), mean_control("damaged")

print("The TMD is tuned to nu * f1 of the intact beam; the crack moves f1 away from it.")
vbix.printf("Control of the peak %s (%%), mean over %s:", P.response, table.concat(speeds, ", "))
local shown, csv = {}, {}
for i, cdr in ipairs(cdrs) do
	local m = base:with{crack = {depth = cdr, x = P.x}}
	local f1 = m:modes()[1].f_hz
	local fz = m:tmds()[1].f_hz
	local fopt = m:with{tmd = {tune_to = "damaged"}}:tmds()[1].f_hz
	local detune = 100 * (fz - fopt) / fopt
	shown[i] = {cdr, f1, fz, fopt, detune, intact[i], retuned[i], retuned[i] - intact[i]}
	csv[i] = shown[i]
end
vbix.print_table({"CDR", "f1 (Hz)", "TMD f (Hz)", "optimal f (Hz)", "detuning (%)", "control intact-tuned (%)",
	"control re-tuned (%)", "recovered (points)"}, shown, {"%.2f", "%.4f", "%.4f", "%.4f", "%+.2f", "%.2f", "%.2f", "%+.2f"})
vbix.printf("The intact beam's f1 is %.4f Hz; the deepest crack detunes the damper by %+.1f %%.", f1u, shown[#shown][5])
vbix.write_csv("tmd_detuning.csv", {"CDR (-)", "f1 (Hz)", "TMD f (Hz)", "optimal f (Hz)", "detuning (%)",
	"control intact-tuned (%)", "control re-tuned (%)", "recovered (%)"}, csv)
vbix.plot{title = "TMD control as the crack grows: intact-tuned vs re-tuned (" .. P.response .. ")",
	xlabel = "crack depth ratio (-)", ylabel = "mean peak control (%)",
	series = {{x = cdrs, y = intact, title = "tuned to the intact beam"},
		{x = cdrs, y = retuned, title = "re-tuned to the cracked beam"}}, file = "tmd_detuning.png"}
print("A passage is short and its forcing broad-band, so the peaks are less sensitive to tuning than a")
print("harmonic response would be; the free vibration after the vehicle leaves is where tuning shows most.")
