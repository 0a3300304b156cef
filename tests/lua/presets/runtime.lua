local t = {}
return { bridge = { L = t.missing.field } }
