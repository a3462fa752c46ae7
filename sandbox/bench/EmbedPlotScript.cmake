# Writes OUTPUT, a C++ file holding sandbox/bench/plot_bench.py (SCRIPT) as a string: the
# bench writes it beside its CSV files and runs it, so the program needs no files beside it.
file(READ ${SCRIPT} text)
set(body "// Generated from sandbox/bench/plot_bench.py by EmbedPlotScript.cmake: edit the .py file.\n")
string(APPEND body "#include \"sandbox/bench/PlotScript.h\"\n\nnamespace tether::sandbox {\n\n")
string(APPEND body "const char* plotScriptSource() {\n  return R\"tether_py(${text})tether_py\";\n}\n\n}  // namespace tether::sandbox\n")
file(WRITE ${OUTPUT}.tmp "${body}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
