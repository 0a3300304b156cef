-- a memory bomb: the allocator cap stops it
local t = {}
for i = 1, math.huge do t[i] = string.rep("x", 1000) .. i end
