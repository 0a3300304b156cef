local P = vbix.params{{"speed", 80, "km/h", "speed"}, {name = "label", default = "run", description = "a label"}}
print("speed", P.speed)
