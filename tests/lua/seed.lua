-- Prints a few math.random numbers (the --seed test).
local t = {}
for i = 1, 5 do t[i] = string.format("%.12f", math.random()) end
print(table.concat(t, " "), math.random(1, 1000000))
