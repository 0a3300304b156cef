-- A small JSON decoder for the tests (trusted scripts load it with dofile).
-- null becomes the sentinel json.null so that keys with null values stay.
local json = {null = setmetatable({}, {__tostring = function() return "null" end})}

local function decode(s)
	local pos = 1
	local function ws() pos = s:find("[^ \t\r\n]", pos) or #s + 1 end
	local function fail(what) error(string.format("JSON: %s at byte %d", what, pos), 0) end
	local value
	local function str()
		local out, i = {}, pos + 1
		while true do
			local c = s:sub(i, i)
			if c == "" then fail("unterminated string") end
			if c == '"' then pos = i + 1; return table.concat(out) end
			if c == "\\" then
				local e = s:sub(i + 1, i + 1)
				local map = {n = "\n", t = "\t", r = "\r", b = "\b", f = "\f", ["/"] = "/", ["\\"] = "\\", ['"'] = '"'}
				if e == "u" then
					out[#out + 1] = utf8.char(tonumber(s:sub(i + 2, i + 5), 16)); i = i + 6
				else
					out[#out + 1] = map[e] or fail("bad escape"); i = i + 2
				end
			else
				out[#out + 1] = c; i = i + 1
			end
		end
	end
	function value()
		ws()
		local c = s:sub(pos, pos)
		if c == "{" then
			local t = {}
			pos = pos + 1; ws()
			if s:sub(pos, pos) == "}" then pos = pos + 1; return t end
			while true do
				ws()
				if s:sub(pos, pos) ~= '"' then fail("expected a key") end
				local k = str(); ws()
				if s:sub(pos, pos) ~= ":" then fail("expected ':'") end
				pos = pos + 1
				t[k] = value(); ws()
				local d = s:sub(pos, pos); pos = pos + 1
				if d == "}" then return t end
				if d ~= "," then fail("expected ',' or '}'") end
			end
		elseif c == "[" then
			local t = {}
			pos = pos + 1; ws()
			if s:sub(pos, pos) == "]" then pos = pos + 1; return t end
			while true do
				t[#t + 1] = value(); ws()
				local d = s:sub(pos, pos); pos = pos + 1
				if d == "]" then return t end
				if d ~= "," then fail("expected ',' or ']'") end
			end
		elseif c == '"' then
			return str()
		elseif s:sub(pos, pos + 3) == "true" then pos = pos + 4; return true
		elseif s:sub(pos, pos + 4) == "false" then pos = pos + 5; return false
		elseif s:sub(pos, pos + 3) == "null" then pos = pos + 4; return json.null
		else
			local num = s:match("^-?%d+%.?%d*[eE]?[-+]?%d*", pos)
			if not num or num == "" then fail("unexpected '" .. c .. "'") end
			pos = pos + #num
			return tonumber(num)
		end
	end
	local v = value(); ws()
	if pos <= #s then fail("trailing text") end
	return v
end

json.decode = decode
return json
