# Lua scenario layer: the API, agreement with the CLI's JSON, the
# sandbox, scenario parameters, presets, and every shipped scenario.
set(LUA_T ${CMAKE_CURRENT_SOURCE_DIR}/lua)
set(LUA_SB ${LUA_T}/sandbox)
set(LUA_P ${LUA_T}/presets)
set(LUA_W ${CMAKE_CURRENT_BINARY_DIR}/lua-work)
file(MAKE_DIRECTORY ${LUA_W})
set(EXPECT sh ${LUA_T}/expect.sh)

function(lua_expect name rc)
  # lua_expect(NAME RC REGEX... -- CMD...)
  add_test(NAME ${name} COMMAND ${EXPECT} ${rc} ${ARGN} WORKING_DIRECTORY ${LUA_W})
endfunction()

add_test(NAME lua_api COMMAND ${VBIX_BIN} script ${LUA_T}/test_api.lua -- ${LUA_P}
         WORKING_DIRECTORY ${LUA_W})
add_test(NAME lua_agree_cli
         COMMAND ${VBIX_BIN} script --trust ${LUA_T}/test_agree.lua -- ${VBIX_BIN} ${LUA_T} ${LUA_W}
         WORKING_DIRECTORY ${LUA_W})

# the sandbox
lua_expect(lua_sandbox_io_open 5 "io_open.lua:1: 'io' is not available in the sandbox"
           -- ${VBIX_BIN} script ${LUA_SB}/io_open.lua)
lua_expect(lua_sandbox_os_execute 5 "os_execute.lua:1: 'os' is not available in the sandbox"
           -- ${VBIX_BIN} script ${LUA_SB}/os_execute.lua)
lua_expect(lua_sandbox_loop 5 "loop.lua:2: instruction budget exceeded"
           -- ${VBIX_BIN} script ${LUA_SB}/loop.lua)
lua_expect(lua_sandbox_memory 5 "memory.lua:3: memory cap exceeded \\(64 MiB\\)"
           -- ${VBIX_BIN} script ${LUA_SB}/memory.lua --max-memory 64)
lua_expect(lua_sandbox_write_absolute 5 "write_abs.lua:1: vbix.write_csv: '/tmp/vbix-escape.csv': absolute paths are not allowed"
           -- ${VBIX_BIN} script ${LUA_SB}/write_abs.lua)
add_test(NAME lua_make_symlink COMMAND ln -sfn ${CMAKE_CURRENT_BINARY_DIR} ${LUA_W}/link)
set_tests_properties(lua_make_symlink PROPERTIES FIXTURES_SETUP lua_symlink)
lua_expect(lua_sandbox_symlink 5 "write_link.lua:2: vbix.write_csv: 'link/vbix-escape.csv' goes through a symbolic link"
           -- ${VBIX_BIN} script ${LUA_SB}/write_link.lua --out-dir ${LUA_W})
set_tests_properties(lua_sandbox_symlink PROPERTIES FIXTURES_REQUIRED lua_symlink)
add_test(NAME lua_make_binary_chunk
         COMMAND ${VBIX_BIN} script --trust ${LUA_SB}/make_binary.lua -- ${LUA_W}/chunk.luac)
set_tests_properties(lua_make_binary_chunk PROPERTIES FIXTURES_SETUP lua_binary_chunk)
lua_expect(lua_sandbox_binary_chunk 5 "chunk.luac: binary chunks are not allowed in the sandbox"
           -- ${VBIX_BIN} script ${LUA_W}/chunk.luac)
set_tests_properties(lua_sandbox_binary_chunk PROPERTIES FIXTURES_REQUIRED lua_binary_chunk)
lua_expect(lua_trust_lifts_sandbox 0 "^pwned$" -- ${VBIX_BIN} script --trust ${LUA_SB}/os_execute.lua)
add_test(NAME lua_sigint COMMAND sh ${LUA_T}/sigint.sh ${VBIX_BIN} ${LUA_SB}/spin.lua)

# runaway scripts that cannot be stopped (security D2-D4, D8): each bounded by
# a small budget or time limit; a hang fails by TIMEOUT
lua_expect(lua_sandbox_pcall_loop 5 "pcall_loop.lua:[0-9]+: instruction budget exceeded"
           -- ${VBIX_BIN} script ${LUA_SB}/pcall_loop.lua --max-instructions 1000000)
add_test(NAME lua_sigint_pcall COMMAND sh ${LUA_T}/sigint.sh ${VBIX_BIN} ${LUA_SB}/pcall_spin.lua ${LUA_W}/sigint)
add_test(NAME lua_sigint_sweep_pcall COMMAND sh ${LUA_T}/sigint.sh ${VBIX_BIN} ${LUA_SB}/sweep_pcall.lua ${LUA_W}/sigint)
lua_expect(lua_sandbox_gc_loop 5 "gc_loop.lua:2: setmetatable: __gc metamethods are not allowed"
           -- ${VBIX_BIN} script ${LUA_SB}/gc_loop.lua)
lua_expect(lua_sandbox_gc_later 5 "gc_later.lua:4: setmetatable: __gc metamethods are not allowed"
           -- ${VBIX_BIN} script ${LUA_SB}/gc_later.lua)
lua_expect(lua_sandbox_pattern 5 "pattern.lua:2: string.find: instruction budget exceeded"
           -- ${VBIX_BIN} script ${LUA_SB}/pattern.lua)
lua_expect(lua_sandbox_pattern_ok 0 "^patterns ok$" -- ${VBIX_BIN} script ${LUA_SB}/pattern_ok.lua)
lua_expect(lua_sandbox_engine_loop 5 "engine_loop.lua:4: run: instruction budget exceeded"
           -- ${VBIX_BIN} script ${LUA_SB}/engine_loop.lua --max-instructions 1000000)
lua_expect(lua_sandbox_max_seconds 5 "engine_loop.lua:4: .*time limit exceeded \\(1 s"
           -- ${VBIX_BIN} script ${LUA_SB}/engine_loop.lua --max-instructions 1000000000000000 --max-seconds 1)
lua_expect(lua_sandbox_max_seconds_sweep 5 "sweep_long.lua:3: .*time limit exceeded \\(1 s"
           -- ${VBIX_BIN} script ${LUA_SB}/sweep_long.lua --max-instructions 1000000000000000 --max-seconds 1)
lua_expect(lua_sandbox_max_seconds_lua 5 "loop.lua:2: time limit exceeded \\(1 s"
           -- ${VBIX_BIN} script ${LUA_SB}/loop.lua --max-instructions 1000000000000000 --max-seconds 1)
set_tests_properties(lua_sandbox_pcall_loop lua_sigint_pcall lua_sigint_sweep_pcall lua_sandbox_gc_loop lua_sandbox_gc_later
  lua_sandbox_pattern lua_sandbox_pattern_ok lua_sandbox_engine_loop lua_sandbox_max_seconds
  lua_sandbox_max_seconds_sweep lua_sandbox_max_seconds_lua PROPERTIES TIMEOUT 10)
# under the sanitizers the engine loop alone takes 7.5 s of the 10 (idle)
if(VBIX_SANITIZE)
  set_tests_properties(lua_sandbox_engine_loop PROPERTIES TIMEOUT 60)
endif()

# values refused, not truncated or turned into NaN/inf (security D9, D14, D15)
lua_expect(lua_values_refused 0 "^values refused$" -- ${VBIX_BIN} script ${LUA_SB}/values.lua --out-dir ${LUA_W}/values)

# histories against the memory cap, writes that fail (D5, lost data)
lua_expect(lua_history_memory_cap 5 "history_big.lua:4: run: the time history needs [0-9]+ bytes .*--max-memory"
           -- ${VBIX_BIN} script ${LUA_SB}/history_big.lua --max-memory 64)
lua_expect(lua_history_every 0 "^decimated.[0-9]+$" -- ${VBIX_BIN} script ${LUA_SB}/history_every.lua --max-memory 4)
add_test(NAME lua_write_full COMMAND sh ${LUA_T}/write_full.sh ${VBIX_BIN} ${LUA_SB}/write_full.lua ${LUA_W}/full)
add_test(NAME lua_make_fifo COMMAND sh -c "mkdir -p '${LUA_W}/fifo' && rm -f '${LUA_W}/fifo/fifo.csv' '${LUA_W}/fifo.lua' && mkfifo '${LUA_W}/fifo/fifo.csv' '${LUA_W}/fifo.lua' && mkdir -p '${LUA_W}/fifo_path' && rm -f '${LUA_W}/fifo_path/x.lua' && mkfifo '${LUA_W}/fifo_path/x.lua'")
set_tests_properties(lua_make_fifo PROPERTIES FIXTURES_SETUP lua_fifo)
lua_expect(lua_write_fifo 5 "write_fifo.lua:2: vbix.write_csv: 'fifo.csv' exists and is not a regular file"
           -- ${VBIX_BIN} script ${LUA_SB}/write_fifo.lua --out-dir ${LUA_W}/fifo)
lua_expect(lua_preset_fifo 2 "fifo.lua' cannot be read \\(a regular .lua file" -- ${VBIX_BIN} modes ${LUA_W}/fifo.lua)
lua_expect(lua_preset_fifo_on_path 2 "unknown preset 'x'" -- env VBIX_PRESET_PATH=${LUA_W}/fifo_path ${VBIX_BIN} modes x)
set_tests_properties(lua_write_fifo lua_preset_fifo lua_preset_fifo_on_path PROPERTIES FIXTURES_REQUIRED lua_fifo TIMEOUT 10)
set_tests_properties(lua_history_memory_cap lua_write_full PROPERTIES TIMEOUT 10)

# errors: file:line, traceback, argument errors
lua_expect(lua_error_traceback 5 "error.lua:2: bad thing" "stack traceback:" "error.lua:3: in local 'outer'"
           -- ${VBIX_BIN} script ${LUA_SB}/error.lua)
lua_expect(lua_argument_error 5 "argerror.lua:2: bad argument #2 to 'shape' \\(number expected, got string\\)"
           -- ${VBIX_BIN} script ${LUA_SB}/argerror.lua)
lua_expect(lua_missing_file 5 "cannot open .*no_such.lua" -- ${VBIX_BIN} script ${LUA_W}/no_such.lua)
lua_expect(lua_unknown_option 1 "unknown option '--frobnicate'"
           -- ${VBIX_BIN} script ${LUA_SB}/params.lua --frobnicate)

# scenario parameters
lua_expect(lua_params_help 0 "^  speed +80 km/h +speed$" "scenario parameters"
           -- ${VBIX_BIN} script ${LUA_SB}/params.lua --help)
lua_expect(lua_params_set 0 "^speed.100$" -- ${VBIX_BIN} script ${LUA_SB}/params.lua --set speed=100km/h)
lua_expect(lua_params_default 0 "^speed.80$" -- ${VBIX_BIN} script ${LUA_SB}/params.lua)
lua_expect(lua_params_unknown 5 "--set sped: not a parameter of this scenario \\(it declares: speed"
           -- ${VBIX_BIN} script ${LUA_SB}/params.lua --set sped=100)
lua_expect(lua_params_bad_value 5 "--set speed=fast: not a number in km/h"
           -- ${VBIX_BIN} script ${LUA_SB}/params.lua --set speed=fast)
lua_expect(lua_model_key_suggest 2 "unknown parameter 'bridge.LL'.*bridge.L"
           -- ${VBIX_BIN} script ${LUA_SB}/params.lua --set bridge.LL=3)
lua_expect(lua_shebang_form 0 "^speed.80$" -- ${VBIX_BIN} ${LUA_SB}/params.lua)

# presets (src/lua/preset.c)
lua_expect(lua_preset_unknown_key 2 "bad_key.lua: unknown parameter 'bridge.LL' \\(did you mean 'bridge.L'"
           -- ${VBIX_BIN} modes ${LUA_P}/bad_key.lua)
lua_expect(lua_preset_syntax_error 2 "syntax.lua:3: '}' expected"
           -- ${VBIX_BIN} modes ${LUA_P}/syntax.lua)
lua_expect(lua_preset_runtime_error 2 "runtime.lua:2: attempt to index a nil value"
           -- ${VBIX_BIN} modes ${LUA_P}/runtime.lua)
lua_expect(lua_preset_not_table 2 "not_table.lua: a preset must return a table of parameters \\(got number\\)"
           -- ${VBIX_BIN} modes ${LUA_P}/not_table.lua)
lua_expect(lua_preset_bad_value 2 "bad_value.lua: bridge.L = -5 m: allowed"
           -- ${VBIX_BIN} modes ${LUA_P}/bad_value.lua)
lua_expect(lua_preset_unknown_name 2 "unknown preset 'nopreset' \\(available: .*pakrashi"
           -- ${VBIX_BIN} modes nopreset)
# presets are data (security D1, D7, D12)
lua_expect(lua_preset_metatable 2 "meta_index.lua: a preset must return a plain table \\(this one has a metatable"
           -- ${VBIX_BIN} modes ${LUA_P}/meta_index.lua)
lua_expect(lua_preset_nested_metatable 2 "nested_meta.lua: 'bridge' is a table with a metatable"
           -- ${VBIX_BIN} modes ${LUA_P}/nested_meta.lua)
lua_expect(lua_preset_nul 2 "nul_value.lua: 'bridge.L' = '45...': the value holds a NUL byte"
           -- ${VBIX_BIN} modes ${LUA_P}/nul_value.lua)
lua_expect(lua_preset_sandboxed 0 "^survived$" -- ${VBIX_BIN} script ${LUA_P}/load_meta.lua)
string(REPEAT "/nonexistent-directory-of-presets" 300 VBIX_LONG_PATH)
lua_expect(lua_preset_path_too_long 2 "VBIX_PRESET_PATH is [0-9]+ bytes long: at most"
           -- env VBIX_PRESET_PATH=${VBIX_LONG_PATH} ${VBIX_BIN} modes pakrashi)
string(REPEAT "/x:" 100 VBIX_MANY_DIRS)
lua_expect(lua_preset_path_too_many 2 "VBIX_PRESET_PATH has more than [0-9]+ directories"
           -- env VBIX_PRESET_PATH=${VBIX_MANY_DIRS} ${VBIX_BIN} modes pakrashi)
set_tests_properties(lua_preset_metatable lua_preset_nested_metatable lua_preset_sandboxed PROPERTIES TIMEOUT 10)

# every shipped scenario runs to completion (fast variants)
file(GLOB_RECURSE VBIX_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scripts/*.lua)
foreach(s ${VBIX_SCENARIOS})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/scripts ${s})
  string(REGEX REPLACE "[/.]" "_" tname ${rel})
  add_test(NAME lua_scenario_${tname}
           COMMAND ${VBIX_BIN} script ${s} --set fast=true --out-dir ${LUA_W}/scenarios
           WORKING_DIRECTORY ${LUA_W})
endforeach()

# the result schema in the Lua tables; the prelude as Lua
add_test(NAME lua_schema COMMAND ${VBIX_BIN} script ${LUA_T}/test_schema.lua WORKING_DIRECTORY ${LUA_W})
add_test(NAME lua_prelude COMMAND ${VBIX_BIN} script ${LUA_T}/test_prelude.lua --out-dir ${LUA_W}/prelude
         WORKING_DIRECTORY ${LUA_W})
add_executable(test_lua_prelude ${LUA_T}/test_prelude.c ${CMAKE_CURRENT_SOURCE_DIR}/check.c)
target_link_libraries(test_lua_prelude PRIVATE vbix_lua)
target_include_directories(test_lua_prelude PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME lua_prelude_compiles COMMAND test_lua_prelude ${CMAKE_SOURCE_DIR}/src/lua/prelude.lua)

# the C entry points of the explorer (scn_describe/run/list)
add_executable(test_lua_entry ${LUA_T}/test_entry.c ${CMAKE_CURRENT_SOURCE_DIR}/check.c)
target_link_libraries(test_lua_entry PRIVATE vbix_lua)
target_include_directories(test_lua_entry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME lua_entry_points COMMAND test_lua_entry ${LUA_T})

# plots: text and file, and a missing gnuplot survived
lua_expect(lua_plot 0 "^text plot: [0-9]+ characters$" "^file plot: .*/plot/mode2.svg$" "mode 2 \\*+"
           -- ${VBIX_BIN} script ${LUA_SB}/plot.lua --out-dir ${LUA_W}/plot)
lua_expect(lua_plot_without_gnuplot 0 "gnuplot not found.*plots are skipped" "^text plot: gnuplot is not available$"
           "^file plot: skipped$" -- env PATH=/nonexistent ${VBIX_BIN} script ${LUA_SB}/plot.lua --out-dir ${LUA_W}/plot)
# the result schema in the command line's JSON and CSV
add_test(NAME lua_schema_cli
         COMMAND ${VBIX_BIN} script --trust ${LUA_T}/test_schema_cli.lua -- ${VBIX_BIN} ${LUA_T}
         WORKING_DIRECTORY ${LUA_W})

# m:road(): the profile of `vbix road --csv` read back through road.file
add_test(NAME lua_road
         COMMAND sh -c "\"$1\" road --set road.class=C --set road.seed=3 --csv road_c3.csv && \"$1\" script \"$2\" -- road_c3.csv"
                 sh ${VBIX_BIN} ${LUA_T}/test_road.lua
         WORKING_DIRECTORY ${LUA_W})

# the study scenarios (scripts/studies/) against the CLI and closed forms
foreach(part classes truck5 envelope retune)
  add_test(NAME lua_studies_${part}
           COMMAND ${VBIX_BIN} script --trust ${LUA_T}/test_studies.lua -- ${VBIX_BIN} ${CMAKE_SOURCE_DIR}/scripts ${LUA_T} ${LUA_W} ${part}
           WORKING_DIRECTORY ${LUA_W})
endforeach()

# m:driveby{} and m:frf{}
lua_expect(lua_driveby_frf 0 "^lua driveby/frf ok" -- ${VBIX_BIN} script ${LUA_T}/test_driveby.lua)
