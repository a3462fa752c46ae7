#pragma once
// The bench's plotting script (sandbox/bench/plot_bench.py, matplotlib), embedded at build time.

namespace tether::sandbox {

const char* plotScriptSource();

}  // namespace tether::sandbox
