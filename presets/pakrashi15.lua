-- The paper's short-span case (Table 3, second row): the pakrashi beam and
-- vehicle on a 15 m span, the crack still at 0.4 L (6 m).
local I, A = 1.5, 9.22 -- m^4, m^2

return {
	description = "Paper case on a 15 m span: crack at 0.4 L = 6 m, otherwise as pakrashi",
	bridge = {
		L = 15, E = 35e9, I = I, A = A, rho = 2000, zeta = 0.03,
		h = math.sqrt(3 * I / A),
	},
	crack = { x = "0.4L", depth = 0, model = "narkis_seed" },
	vehicle = {
		model = "quarter_car",
		mb = 35000, mw = 5000, kb = 5.1e6, cb = 6e4, kw = 9.6e6, cw = 6e4,
		v0 = "80km/h", a = 0, x0 = 0,
	},
	tmd = {
		count = 1, mu = 0.03, x = "0.5L",
		rule = "ghosh_basu", damping = "sqrt_mu_half", tune_to = "intact",
	},
	sim = { modes = 10, convective = false },
}
