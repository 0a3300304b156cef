#!/usr/bin/env vbix
-- Teaching: braking on the bridge. The braking_truck preset brakes at
-- 4 m/s^2 from 60 km/h, starting 10 m before the span: it stops on the
-- bridge, which then rings down around the static deflection under the
-- parked truck. Compares with the same truck crossing at constant speed.
-- (The preset's crack is left out here so that the static deflection has
-- a closed form.) Writes braking.csv and braking.png.
local P = vbix.params{
	description = "Braking on the bridge: a truck stops on the span; compared with a constant-speed crossing",
	{"decel", 4.0, "m/s^2", "braking deceleration", min = 0.5, max = 10},
	{"fast", false, "", "coarser plots"},
}

local brake = vbix.model("braking_truck", {vehicle = {a = -P.decel}, tmd = {count = 0}, crack = {depth = 0}})
local cruise = brake:with{vehicle = {a = 0, x0 = 0}}
local k = brake:kinematics()
local L, E, I = brake:get("bridge.L"), brake:get("bridge.E"), brake:get("bridge.I")
local v0 = brake:get("vehicle.v0")
vbix.printf("The truck (%.0f kN) brakes at %g m/s^2 from %.0f km/h, starting at x0 = %g m.", brake:weight() / 1000,
	P.decel, v0 * 3.6, brake:get("vehicle.x0"))
if not k.stopped then
	vbix.printf("It does not stop on the span (it leaves at t = %.2f s): brake harder with --set decel=...", k.t_exit)
	return
end
vbix.printf("It stops after %.2f s at x = %.2f m (v0^2 / 2a = %.2f m from x0).", k.t_stop, k.x_end,
	v0 ^ 2 / (2 * P.decel))

local step = P.fast and 8 or 2
local rb = brake:simulate{tmd = false, history = true, every = step}
local rc = cruise:simulate{tmd = false, history = true, every = step}
local Hb, Hc = rb.history, rc.history

-- static midspan deflection under P at a (a <= L/2; mirror otherwise)
local a = k.x_end <= L / 2 and k.x_end or L - k.x_end
local w_static = brake:weight() * a * (3 * L ^ 2 - 4 * a ^ 2) / (48 * E * I)
local w_end = Hb.bridge_disp[Hb.n]
vbix.printf("Parked at %.2f m, the truck deflects midspan statically by %.2f mm (P a (3 L^2 - 4 a^2) / 48 E I);", k.x_end,
	1000 * w_static)
vbix.printf("at the end of the run the bridge sits at %.2f mm, still ringing down around it.", 1000 * w_end)

vbix.print_table({"", "braking", "constant speed"}, {
	{"peak midspan deflection (mm)", 1000 * rb.overall.bridge_disp, 1000 * rc.overall.bridge_disp},
	{"peak midspan acceleration (m/s^2)", rb.overall.bridge_acc, rc.overall.bridge_acc},
	{"peak body acceleration (m/s^2)", rb.overall.body_acc, rc.overall.body_acc},
	{"min contact force (kN)", rb.min_contact_force / 1000, rc.min_contact_force / 1000},
}, {"%s", "%.3f", "%.3f"})
print("Braking keeps the load on the span: the bridge ends up carrying it statically, and the free")
print("vibration decays around that deflection instead of around zero. (Only vertical dynamics are")
print("modelled: the horizontal braking force and the pitch of a real truck are not.)")

local rows = {}
for i = 1, Hb.n do
	rows[i] = {Hb.t[i], Hb.x_v[i], Hb.bridge_disp[i], Hb.contact_force[i], Hc.bridge_disp[i] or 0}
end
vbix.write_csv("braking.csv", {"t (s)", "x_v braking (m)", "bridge_disp braking (m)", "contact force braking (N)",
	"bridge_disp constant speed (m)"}, rows)
vbix.plot{title = "Braking truck vs constant speed: midspan deflection", xlabel = "time (s)",
	ylabel = "midspan deflection (mm, down)",
	series = {{x = Hb.t, y = vbix.scale(Hb.bridge_disp, 1000), title = "braking"},
		{x = Hc.t, y = vbix.scale(Hc.bridge_disp, 1000), title = "constant speed"}}, file = "braking.png"}
