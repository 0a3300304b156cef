-- Writes one file of each kind into the output directory (read back by
-- test_agree.lua).
vbix.write_csv("sub/table.csv", {"v (km/h)", "label", "control (%)"}, {{40, "a, b", -0.5}, {80, 'q"uote', 12.25}})
vbix.write_json("result.json", {n = 3, list = {1, 2.5}, name = "x", nested = {ok = true}})
vbix.write_text("note.md", "# note\n")
vbix.write_history("history.csv", vbix.model{sim = {modes = 2}}:simulate{tmd = false, history = true, every = 100}.history)
