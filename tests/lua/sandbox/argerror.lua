local m = vbix.model()
m:shape(1, "middle")
