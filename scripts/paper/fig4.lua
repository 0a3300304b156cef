#!/usr/bin/env vbix
-- Fig. 4 of the paper: the optimal tuning ratio against the beam's damping
-- ratio for mass ratios 0.5 % to 3 %: the exact Ghosh-Basu rule (eq. 30)
-- and the paper's simplified form nu = 1 - mu - 2 zeta^2 (eq. 36, "M" in
-- the paper's legend). Writes fig4.csv and fig4.png.
local P = vbix.params{
	description = "Fig. 4: tuning ratio vs beam damping, exact Ghosh-Basu vs the simplified eq. 36",
	{"zeta_max", 0.1, "", "largest beam damping ratio", min = 0.01, max = 0.5},
	{"fast", false, "", "fewer points (11 instead of 101)"},
}

local mus = {0.005, 0.01, 0.02, 0.03}
local zetas = vbix.linspace(0, P.zeta_max, P.fast and 11 or 101)
local series, rows, shown = {}, {}, {}
for _, mu in ipairs(mus) do
	local exact, simple = {}, {}
	local worst = 0
	for i, z in ipairs(zetas) do
		exact[i] = vbix.tune("ghosh_basu", mu, z)
		simple[i] = vbix.tune("ghosh_basu_eq36", mu, z)
		worst = math.max(worst, math.abs(exact[i] - simple[i]))
		rows[#rows + 1] = {mu, z, exact[i], simple[i]}
	end
	local pct = string.format("%g %%", 100 * mu)
	series[#series + 1] = {x = zetas, y = exact, title = "mu = " .. pct}
	series[#series + 1] = {x = zetas, y = simple, title = "mu = " .. pct .. " (M)"}
	shown[#shown + 1] = {pct, exact[1], simple[1], worst}
end
vbix.write_csv("fig4.csv", {"mu (-)", "zeta (-)", "nu exact eq. 30 (-)", "nu eq. 36 (-)"}, rows)
vbix.plot{title = "Fig. 4: optimal tuning ratio vs beam damping (M = eq. 36)", xlabel = "beam damping ratio zeta (-)",
	ylabel = "tuning ratio nu (-)", series = series, file = "fig4.png"}

vbix.printf("Fig. 4: exact (eq. 30) vs simplified (eq. 36) tuning ratio, zeta from 0 to %g", P.zeta_max)
vbix.print_table({"mu", "nu exact at zeta 0", "nu eq. 36 at zeta 0", "largest |difference|"}, shown,
	{"%s", "%.5f", "%.5f", "%.2e"})
vbix.printf("paper: eq. 36 is practically the exact rule (linear in mu, quadratic in zeta); at mu = zeta = 3 %%:")
vbix.printf("vbix: nu exact %.5f (paper 0.9691), eq. 36 %.5f", vbix.tune("ghosh_basu", 0.03, 0.03),
	vbix.tune("ghosh_basu_eq36", 0.03, 0.03))
