return { bridge = { L = -5 } }
