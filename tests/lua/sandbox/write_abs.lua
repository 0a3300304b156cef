vbix.write_csv("/tmp/vbix-escape.csv", {"a"}, {{1}})
