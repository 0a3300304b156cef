return {
  bridge = { L = 45 },
  crack = { depth = 0.2 x = 3 },
}
