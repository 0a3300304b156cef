local P = vbix.params{{"speed", 80, "km/h", "speed"}}
print("speed", P.speed)
