-- A light case for teaching: a 30 m concrete footbridge (f1 about 2 Hz)
-- crossed by a 3 t maintenance vehicle at 20 km/h, with a Den Hartog TMD
-- (mu 2 %) at midspan. The slab section: A = 1.2 m^2, I = 0.119 m^4.
local I, A = 0.119, 1.2

return {
	description = "Footbridge: 30 m concrete span (f1 ~ 2 Hz), 3 t vehicle at 20 km/h, Den Hartog TMD mu 2 %",
	bridge = {
		L = 30, E = 33e9, I = I, A = A, rho = 2500, zeta = 0.01,
		h = math.sqrt(3 * I / A),
	},
	crack = { x = "0.5L", depth = 0, model = "narkis_seed" },
	vehicle = {
		model = "quarter_car",
		mb = 2500, mw = 500,   -- kg
		kb = 2.5e5, cb = 1e4,  -- body mode about 1.6 Hz
		kw = 1.5e6, cw = 2e3,
		v0 = "20km/h", a = 0, x0 = 0,
	},
	tmd = {
		count = 1, mu = 0.02, x = "0.5L",
		rule = "den_hartog", damping = "den_hartog", tune_to = "intact",
	},
	sim = { modes = 10, convective = true },
}
