#!/usr/bin/env vbix
-- Study: re-tuning the TMD to the damaged frequency. The TMD is built for
-- the intact beam (k_z = m_z (nu omega_u)^2); a crack lowers omega_1 and
-- detunes it. Once the damaged frequency omega_d is known, re-tuning sets
-- k_z = m_z (nu omega_d)^2 (here through tmd.nu = nu omega_d / omega_u,
-- which is what tmd.tune_to = damaged does with the modal omega_d), and
-- the table shows the control recovered at each depth.
--
-- identified_frequency(m) gives the damaged frequency used for the
-- re-tuning: by default identified by drive-by (docs/physics.md §13.1), the
-- quarter car crossing at identify_speed, the shift of the identified
-- frequency between the healthy and the cracked beam added to the intact
-- f1; identify = modal uses the cracked beam's modal f1 (what the
-- re-tuning would be with the frequency known exactly). Writes retune.csv
-- and retune.png.
local P = vbix.params{
	description = "Re-tuning the TMD to the damaged frequency: the control recovered at each crack depth",
	{"response", "bridge_acc", "", "peak used for the control", choices = {"bridge_disp", "bridge_vel",
		"bridge_acc", "body_acc", "wheel_acc", "moment"}},
	{"identify", "driveby", "", "where the damaged frequency comes from", choices = {"driveby", "modal"}},
	{"identify_speed", 5, "m/s", "speed of the drive-by passage that identifies it"},
	{"fast", false, "", "three modes and three depths"},
}

local base = P.fast and vbix.model{sim = {modes = 3}} or vbix.model()
local depths = P.fast and {0, 0.2, 0.35} or vbix.range(0, 0.35, 0.05)
local f_u = base:with{crack = {depth = 0}}:modes()[1].f_hz
local nu = base:with{crack = {depth = 0}}:tmds()[1].nu

-- the damaged frequency the re-tuning uses, Hz
local function identified_frequency(m)
	if P.identify == "modal" then
		return m:modes()[1].f_hz
	end
	local d = m:with{vehicle = {v0 = P.identify_speed}}:driveby{}
	return f_u + d.damage.shift.mean
end

local rows, ctl_n, ctl_r = {}, {}, {}
for i, cdr in ipairs(depths) do
	local m = base:with{crack = {depth = cdr}}
	local f_d = identified_frequency(m)
	local retuned = m:with{tmd = {nu = nu * f_d / f_u}}
	local rn, rr = m:run(), retuned:run()
	ctl_n[i] = rn.control_pct.overall[P.response]
	ctl_r[i] = rr.control_pct.overall[P.response]
	rows[i] = {cdr, f_d, m:tmds()[1].f_hz, retuned:tmds()[1].f_hz, rn.cases.no_tmd.overall[P.response],
		rn.cases.tmd.overall[P.response], rr.cases.tmd.overall[P.response], ctl_n[i], ctl_r[i],
		ctl_r[i] - ctl_n[i]}
end
vbix.printf("Intact f1 = %.4f Hz, nu = %.5f; f_d %s; the re-tuned TMD sits at nu f_d. Peaks of %s:", f_u, nu,
	P.identify == "modal" and "modal" or string.format("identified by drive-by at %g m/s", P.identify_speed),
	P.response)
local header = {"CDR", "f_d (Hz)", "TMD f (Hz)", "re-tuned f (Hz)", "no TMD", "intact-tuned", "re-tuned",
	"control intact-tuned (%)", "control re-tuned (%)", "recovered (points)"}
vbix.print_table(header, rows, {"%.2f", "%.4f", "%.4f", "%.4f", "%.5g", "%.5g", "%.5g", "%.2f", "%.2f", "%+.2f"})
-- the re-tuning by hand is tmd.tune_to = damaged: the same stiffness
local m = base:with{crack = {depth = depths[#depths]}}
local k_hand = m:with{tmd = {nu = nu * identified_frequency(m) / f_u}}:tmds()[1].k
local k_rule = m:with{tmd = {tune_to = "damaged"}}:tmds()[1].k
vbix.printf("k_z = m_z (nu omega_d)^2 = %.6g N/m (tmd.tune_to = damaged: %.6g N/m)", k_hand, k_rule)
vbix.write_csv("retune.csv", {"CDR (-)", "f_d (Hz)", "TMD f (Hz)", "retuned f (Hz)", "no_tmd", "intact_tuned",
	"retuned", "control intact-tuned (%)", "control re-tuned (%)", "recovered (%)"}, rows)
vbix.plot{title = "Re-tuning to the damaged frequency (" .. P.response .. ")", xlabel = "crack depth ratio (-)",
	ylabel = "peak control (%)", series = {{x = depths, y = ctl_n, title = "tuned to the intact beam"},
		{x = depths, y = ctl_r, title = "re-tuned to f_d"}}, file = "retune.png"}
