return { crack = { {depth = 0.2, x = 10}, {depth = 0.1, x = "0.8L"} }, tmd = { count = 2 }, tmd2 = { x = "0.25L" } }
