-- writes a binary chunk (trusted) for the sandbox to refuse
local f = assert(io.open(arg[1], "wb"))
f:write(string.dump(function() return 1 end))
f:close()
