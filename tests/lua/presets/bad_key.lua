return { bridge = { L = 45, LL = 3 } }
