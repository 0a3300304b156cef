-- writes through a symbolic link that leads out of the output directory
vbix.write_csv("link/vbix-escape.csv", {"a"}, {{1}})
