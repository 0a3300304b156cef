-- an error deep in a call chain: file:line and a traceback
local function inner() error("bad thing") end
local function outer() inner() end
outer()
