/* STUB: the Lua API (issue 4). */
