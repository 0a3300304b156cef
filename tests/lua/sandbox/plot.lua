-- A text plot and a file plot; without gnuplot both are skipped with a warning.
local xs, ys = vbix.model():shape_grid(2, 41)
local spec = {title = "mode 2", xlabel = "x (m)", ylabel = "Phi (-)", series = {{x = xs, y = ys, title = "mode 2"}},
	width = 60, height = 15}
local text, why = vbix.plot(spec)
spec.file = "plot/mode2.svg"
local path = vbix.plot(spec)
print("text plot: " .. (text and #text .. " characters" or why))
print("file plot: " .. (path or "skipped"))
