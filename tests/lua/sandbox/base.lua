-- prints the span of the base model (test_entry.c)
print("L", vbix.model():get("bridge.L"))
