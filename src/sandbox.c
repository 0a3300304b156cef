/* STUB: the Lua sandbox (presets, scenarios). */
