-- A 40 t truck brakes hard (4 m/s^2) from 60 km/h, starting 10 m before the
-- paper's 45 m bridge: it stops on the span near midspan (x = 24.7 m) and
-- the bridge rings down with the truck parked on it. Cracked at 18 m (CDR
-- 0.2); convective term on, as for any real vehicle.
local I, A = 1.5, 9.22

return {
	description = "Braking truck: 60 km/h, -4 m/s^2 from x0 = -10 m, stops at 24.7 m on the cracked 45 m beam",
	bridge = {
		L = 45, E = 35e9, I = I, A = A, rho = 2000, zeta = 0.03,
		h = math.sqrt(3 * I / A),
	},
	crack = { x = 18, depth = 0.2, model = "narkis_seed" },
	vehicle = {
		model = "quarter_car",
		mb = 35000, mw = 5000, kb = 5.1e6, cb = 6e4, kw = 9.6e6, cw = 6e4,
		v0 = "60km/h", a = -4, x0 = -10,
	},
	tmd = {
		count = 1, mu = 0.03, x = "0.5L",
		rule = "ghosh_basu", damping = "sqrt_mu_half", tune_to = "intact",
	},
	sim = { modes = 10, convective = true, t_free = 10 },
}
