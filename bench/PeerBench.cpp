//===- PeerBench.cpp - the synthetic character on the engines rigc replaces -===//
//
// Workload (2) of docs/performance.md on the peers a game programmer would
// embed instead of rigc: muparser, LuaJIT (default and raised trace limits)
// and Lua 5.4. They evaluate the expressions as written: PeerSource
// translates the -O0 lowered IR (no rigc optimization) into each language.
// Inputs change every iteration, exactly as in RigBench.cpp (std::mt19937(42),
// uniform(-90, 90) on every input plug, 64 poses, cycled), and every peer is
// checked against the generated C++ (1e-4 relative) before it is timed.
//
// What one timed iteration is, per peer:
//   muparser   copy the input channels into double slots, Eval one mu::Parser
//              per expression in dependency order, store each result in its
//              slot and its float channel.
//   LuaJIT     one lua_pcall of a generated Lua function for the whole
//              character that reads and writes the float channel array
//              through an FFI float* (bound once: the engine's buffer does
//              not move), so no copy at all.
//   Lua 5.4    the same function over a Lua table: the input channels are
//              copied into the table and the output channels back out every
//              iteration, and that copy is timed (it is what embedding costs).
//
// LuaJIT and Lua 5.4 both export the lua_* API, so they cannot both be linked
// into one executable. Lua 5.4 is linked; LuaJIT is dlopen()ed with
// RTLD_LOCAL | RTLD_DEEPBIND and called through the few 5.1 API entry points
// declared below, which keeps each library's calls inside itself.
//
//===----------------------------------------------------------------------===//
#include "PeerSource.h"

#include "frontend/Frontend.h"
#include "ir/Rig.h"
#include "passes/PassManager.h"
#include "rigc/Program.h"

#include "synthetic134.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#ifdef RIGC_HAVE_MUPARSER
#include <muParser.h>
#endif
#ifdef RIGC_HAVE_LUAJIT
#include <dlfcn.h>
#endif
#ifdef RIGC_HAVE_LUA54
#include <lua.hpp>
#endif

namespace {

constexpr int kPoses = 64;

struct PeerWorkload {
  rigc::Program program;                 ///< the plug table, as the .rigb has it
  std::vector<std::vector<float>> poses; ///< channel arrays, plug order of the .rigb
  std::vector<std::vector<float>> reference; ///< each pose through the generated C++
  std::vector<uint32_t> inputPlugs;      ///< plugs no expression writes
  std::vector<uint32_t> outputPlugs;     ///< plugs some expression writes
  rigc::ir::Module module;               ///< -O0 IR: the expressions as written
  std::vector<size_t> order;             ///< dependency order of module.functions
  std::vector<std::vector<uint32_t>> functionInputs, functionOutputs; ///< plug indices
};

PeerWorkload loadWorkload() {
  PeerWorkload w;
  std::ifstream in(RIGC_SYNTHETIC_RIGB, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  auto status = rigc::Program::load(bytes, w.program);
  if (!status.ok())
    throw std::runtime_error("cannot load " RIGC_SYNTHETIC_RIGB ": " + status.message);
  if (w.program.plugCount() != static_cast<uint32_t>(rig::kNumPlugs))
    throw std::runtime_error("the .rigb and the generated C++ disagree on the plug table");
  for (uint32_t p = 0; p < w.program.plugCount(); ++p)
    (w.program.isOutput(p) ? w.outputPlugs : w.inputPlugs).push_back(p);
  // The same poses as RigBench.cpp's Workload: same generator, seed, order.
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> angle(-90.0f, 90.0f);
  for (int k = 0; k < kPoses; ++k) {
    std::vector<float> channels(w.program.plugCount(), 0.0f);
    w.program.initializeChannels(channels);
    for (uint32_t p : w.inputPlugs)
      channels[p] = angle(rng);
    std::vector<float> ref = channels;
    rig::evaluateRig(ref.data());
    w.poses.push_back(std::move(channels));
    w.reference.push_back(std::move(ref));
  }
  // The lowered IR with the -O0 pipeline (verification only, no rewrite).
  rigc::SourceManager sm;
  std::ostringstream errors;
  rigc::DiagnosticEngine diag(sm, errors);
  std::vector<rigc::ast::Expression> exprs;
  if (!rigc::frontend::readFile(RIGC_SYNTHETIC_XML, sm, diag, exprs))
    throw std::runtime_error(errors.str());
  for (const auto &e : exprs) {
    rigc::ir::Function f;
    if (!rigc::frontend::lowerToIR(e, diag, f))
      throw std::runtime_error(errors.str());
    w.module.functions.push_back(std::move(f));
  }
  rigc::passes::PassManager pm;
  std::string error;
  if (!pm.addPasses(rigc::passes::pipelineForLevel(0, false), error))
    throw std::runtime_error(error);
  diag.setWarningsEnabled(false);
  if (!pm.run(w.module, diag, errors) || !rigc::ir::orderByDependency(w.module, w.order, diag))
    throw std::runtime_error(errors.str());
  for (const auto &f : w.module.functions) {
    std::vector<uint32_t> ins, outs;
    for (const auto &i : f.inputs)
      ins.push_back(w.program.findPlug(i.plug));
    for (const auto &o : f.outputs)
      outs.push_back(w.program.findPlug(o.plug));
    for (uint32_t p : ins)
      if (p == rigc::Program::kNoPlug)
        throw std::runtime_error("expression '" + f.name + "' reads a plug the .rigb lacks");
    for (uint32_t p : outs)
      if (p == rigc::Program::kNoPlug)
        throw std::runtime_error("expression '" + f.name + "' writes a plug the .rigb lacks");
    w.functionInputs.push_back(std::move(ins));
    w.functionOutputs.push_back(std::move(outs));
  }
  return w;
}

/// The workload, or nullptr with `error` set (loading once either way).
const PeerWorkload *workload(std::string &error) {
  static std::string loadError;
  static std::unique_ptr<PeerWorkload> w = [] {
    try {
      return std::make_unique<PeerWorkload>(loadWorkload());
    } catch (const std::exception &e) {
      loadError = e.what();
      return std::unique_ptr<PeerWorkload>();
    }
  }();
  error = loadError;
  return w.get();
}

/// A peer engine: prepare() compiles the character for one channel buffer
/// (the buffer the timed loop uses, which never moves) and returns an error
/// message or ""; evaluate() is one character's work on that buffer.
template <typename Peer> void runPeer(benchmark::State &state, Peer &peer) {
  std::string error;
  const PeerWorkload *w = workload(error);
  if (!w) {
    state.SkipWithError(("cannot build the workload: " + error).c_str());
    return;
  }
  std::vector<float> channels = w->poses[0];
  error = peer.prepare(*w, channels);
  if (!error.empty()) {
    state.SkipWithError(error.c_str());
    return;
  }
  // Every pose, through the same path as the timed loop, against the
  // generated C++.
  for (size_t k = 0; k < w->poses.size(); ++k) {
    for (uint32_t p : w->inputPlugs)
      channels[p] = w->poses[k][p];
    peer.evaluate(channels);
    for (size_t p = 0; p < channels.size(); ++p) {
      float ref = w->reference[k][p];
      if (!(std::fabs(channels[p] - ref) <= 1e-4f * std::max(1.0f, std::fabs(ref)))) {
        char msg[256];
        std::snprintf(msg, sizeof msg, "peer disagrees with the generated C++ on plug %s: %g, not %g",
                      std::string(w->program.plugName(static_cast<uint32_t>(p))).c_str(),
                      channels[p], ref);
        state.SkipWithError(msg);
        return;
      }
    }
  }
  // Untimed warm-up over every pose, so LuaJIT records and compiles its
  // traces (and the caches fill) here rather than inside the measurement.
  for (size_t k = 0; k < 16 * kPoses; ++k) {
    for (uint32_t p : w->inputPlugs)
      channels[p] = w->poses[k % kPoses][p];
    peer.evaluate(channels);
  }
  size_t k = 0;
  for (auto _ : state) {
    // A fresh pose every iteration, as RigBench's runCharacter.
    const std::vector<float> &pose = w->poses[k++ % kPoses];
    for (uint32_t p : w->inputPlugs)
      channels[p] = pose[p];
    peer.evaluate(channels);
    benchmark::DoNotOptimize(channels.data());
    benchmark::ClobberMemory();
  }
  // The counters of RigBench.cpp, so the rows compare column for column.
  state.counters["expressions"] = w->program.expressionCount();
  state.counters["ns/character"] = benchmark::Counter(
      static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns/expr"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * w->program.expressionCount(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// With RIGC_PEER_DUMP=DIR set, each peer's generated source is written to
/// DIR/NAME, to read what a peer is really given (or to run it by hand).
void dumpSource(const char *name, const std::string &text) {
  const char *dir = std::getenv("RIGC_PEER_DUMP");
  if (!dir || !*dir)
    return;
  std::ofstream out(std::string(dir) + "/" + name);
  out << text;
}

#if defined(RIGC_HAVE_LUAJIT) || defined(RIGC_HAVE_LUA54)
/// The whole character's Lua statements in dependency order, each expression
/// a `do ... end` block (its locals die there: Lua allows 200 per function).
std::string luaBody(const PeerWorkload &w, int indexBase) {
  std::string body;
  for (size_t fi : w.order) {
    const auto &ins = w.functionInputs[fi];
    const auto &outs = w.functionOutputs[fi];
    body += rigc::bench::toLuaBlock(
        w.module.functions[fi],
        [&](uint32_t k) { return "c[" + std::to_string(ins.at(k) + indexBase) + "]"; },
        [&](uint32_t k) { return "c[" + std::to_string(outs.at(k) + indexBase) + "]"; });
  }
  return body;
}

/// Lua reports "synthetic134:LINE: message"; name the expression whose
/// `do -- NAME` block holds LINE, so the error says which one failed.
std::string nameLuaError(const std::string &source, const std::string &message) {
  const std::string chunk = "synthetic134:";
  size_t at = message.find(chunk);
  if (at == std::string::npos)
    return message;
  long line = std::strtol(message.c_str() + at + chunk.size(), nullptr, 10);
  std::istringstream in(source);
  std::string text, expression;
  for (long n = 1; n <= line && std::getline(in, text); ++n)
    if (size_t d = text.find("do -- "); d != std::string::npos)
      expression = text.substr(d + 6);
  return expression.empty() ? message : "expression '" + expression + "': " + message;
}
#endif

//===--- muparser ---------------------------------------------------------===//

#ifdef RIGC_HAVE_MUPARSER
class MuparserPeer {
public:
  std::string prepare(const PeerWorkload &w, std::vector<float> &) {
    w_ = &w;
    slots_.assign(w.program.plugCount(), 0.0);
    const auto &helpers = rigc::bench::muparserHelpers();
    std::string dump;
    for (size_t fi : w.order) {
      const auto &f = w.module.functions[fi];
      std::string text;
      try {
        text = rigc::bench::toMuparser(f, [](uint32_t k) { return "i" + std::to_string(k); });
        auto p = std::make_unique<mu::Parser>();
        for (const auto &h : helpers.unary) p->DefineFun(h.name, h.fn);
        for (const auto &h : helpers.binary) p->DefineFun(h.name, h.fn);
        for (const auto &h : helpers.ternary) p->DefineFun(h.name, h.fn);
        for (const auto &h : helpers.quinary) p->DefineFun(h.name, h.fn);
        for (uint32_t k = 0; k < w.functionInputs[fi].size(); ++k)
          p->DefineVar("i" + std::to_string(k), &slots_[w.functionInputs[fi][k]]);
        dump += f.name + ": " + text + "\n";
        p->SetExpr(text);
        p->Eval(); // parse now: a syntax error is reported here, not mid-timing
        parsers_.push_back(std::move(p));
        outputs_.push_back(&w.functionOutputs[fi]);
      } catch (const mu::Parser::exception_type &e) {
        return "muparser cannot compile expression '" + f.name + "': " + e.GetMsg() + " in `" +
               text + "`";
      } catch (const std::exception &e) {
        return std::string("muparser: ") + e.what();
      }
    }
    dumpSource("synthetic134.muparser", dump);
    return "";
  }

  void evaluate(std::vector<float> &channels) {
    for (uint32_t p : w_->inputPlugs)
      slots_[p] = channels[p];
    for (size_t i = 0; i < parsers_.size(); ++i) {
      const std::vector<uint32_t> &outs = *outputs_[i];
      if (outs.size() == 1) {
        double v = parsers_[i]->Eval();
        slots_[outs[0]] = v;
        channels[outs[0]] = static_cast<float>(v);
      } else {
        int n = 0;
        const double *v = parsers_[i]->Eval(n);
        for (size_t k = 0; k < outs.size() && k < static_cast<size_t>(n); ++k) {
          slots_[outs[k]] = v[k];
          channels[outs[k]] = static_cast<float>(v[k]);
        }
      }
    }
  }

private:
  const PeerWorkload *w_ = nullptr;
  std::vector<double> slots_; ///< one double per plug; the parsers' variables point here
  std::vector<std::unique_ptr<mu::Parser>> parsers_;    ///< in dependency order
  std::vector<const std::vector<uint32_t> *> outputs_; ///< each parser's output plugs
};

void BM_Synthetic134_Muparser(benchmark::State &state) {
  MuparserPeer peer;
  runPeer(state, peer);
}
BENCHMARK(BM_Synthetic134_Muparser);
#endif

//===--- LuaJIT -----------------------------------------------------------===//

#ifdef RIGC_HAVE_LUAJIT
/// The Lua 5.1 API entry points the LuaJIT peer needs, from the dlopen()ed
/// library (all real functions in 5.1, none a macro).
struct LuaJitApi {
  struct State;
  static constexpr int kRegistryIndex = -10000; // LUA_REGISTRYINDEX in 5.1
  void *handle = nullptr;
  State *(*newstate)();
  void (*openlibs)(State *);
  int (*loadbuffer)(State *, const char *, size_t, const char *);
  int (*pcall)(State *, int, int, int);
  const char *(*tolstring)(State *, int, size_t *);
  void (*settop)(State *, int);
  void (*pushlightuserdata)(State *, void *);
  int (*ref)(State *, int);
  void (*rawgeti)(State *, int, int);
  void (*close)(State *);

  /// The library, once; nullptr with `error` set when it cannot be used.
  static const LuaJitApi *get(std::string &error) {
    static std::string loadError;
    static LuaJitApi api;
    static bool ok = [] {
      api.handle = dlopen(RIGC_LUAJIT_LIBRARY, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
      if (!api.handle) {
        loadError = dlerror();
        return false;
      }
      bool all = true;
      auto sym = [&](auto &fn, const char *name) {
        void *p = dlsym(api.handle, name);
        all = all && p;
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(p);
      };
      sym(api.newstate, "luaL_newstate");
      sym(api.openlibs, "luaL_openlibs");
      sym(api.loadbuffer, "luaL_loadbuffer");
      sym(api.pcall, "lua_pcall");
      sym(api.tolstring, "lua_tolstring");
      sym(api.settop, "lua_settop");
      sym(api.pushlightuserdata, "lua_pushlightuserdata");
      sym(api.ref, "luaL_ref");
      sym(api.rawgeti, "lua_rawgeti");
      sym(api.close, "lua_close");
      if (!all)
        loadError = "a Lua API function is missing from " RIGC_LUAJIT_LIBRARY;
      return all;
    }();
    error = loadError;
    return ok ? &api : nullptr;
  }
};

/// The trace limits of BM_Synthetic134_LuaJIT_RaisedTraces: room for one long
/// root trace through all 134 expressions (maxrecord IR instructions,
/// maxirconst constants, maxsnap snapshots, its machine code in maxmcode KB)
/// and a side trace per select arm (maxside), and no warm-up threshold to
/// wait for (hotloop and hotexit 1).
///
/// What was measured on this character (LuaJIT 2.1.0-beta3, RIGC_LUAJIT_VERBOSE):
/// with the defaults the root trace aborts ("trace too long", the ~800 IR
/// constants exceed maxirconst=500) until the function is blacklisted, and it
/// runs in the interpreter, where each FFI float* access is a slow metamethod.
/// maxirconst alone lets it compile but the 64 traces overflow maxmcode=512KB
/// and the JIT flushes and recompiles forever (100x slower still); with
/// maxmcode too it is ~2.4x off the full set below, which hotexit/hotloop=1
/// close (the side traces then form from the first exit taken).
constexpr const char *kRaisedTraceLimits =
    "jit.opt.start('maxtrace=10000', 'maxrecord=40000', 'maxirconst=10000', "
    "'maxside=1000', 'maxsnap=2000', 'maxmcode=8192', 'sizemcode=256', "
    "'hotloop=1', 'hotexit=1')";

/// kRaisedTraceLimits, or RIGC_LUAJIT_RAISED_OPTS (space-separated jit.opt
/// settings such as "maxrecord=40000 hotloop=1") to try others.
std::string raisedTraceLimits() {
  const char *env = std::getenv("RIGC_LUAJIT_RAISED_OPTS");
  if (!env || !*env)
    return kRaisedTraceLimits;
  std::istringstream in(env);
  std::string call = "jit.opt.start(", opt;
  for (bool first = true; in >> opt; first = false)
    call += (first ? "'" : ", '") + opt + "'";
  return call + ")";
}

class LuaJitPeer {
public:
  explicit LuaJitPeer(bool raisedLimits) : raised_(raisedLimits) {}
  ~LuaJitPeer() {
    if (L_)
      api_->close(L_);
  }

  std::string prepare(const PeerWorkload &w, std::vector<float> &channels) {
    std::string error;
    api_ = LuaJitApi::get(error);
    if (!api_)
      return "cannot load LuaJIT (" RIGC_LUAJIT_LIBRARY "): " + error;
    L_ = api_->newstate();
    if (!L_)
      return "LuaJIT: cannot create a state";
    api_->openlibs(L_);
    if (raised_ && !run(raisedTraceLimits().c_str(), "=trace-limits", 0, 0, error))
      return "LuaJIT: cannot raise the trace limits: " + error;
    std::string source;
    try {
      // The binder casts the engine's channel pointer once and returns the
      // per-frame function, which indexes it from 0 like C.
      source = "local ffi = require('ffi')\n" + rigc::bench::luaPrelude() +
               "return function(ptr)\n  local c = ffi.cast('float*', ptr)\n  return function()\n" +
               luaBody(w, 0) + "  end\nend\n";
    } catch (const std::exception &e) {
      return std::string("LuaJIT: ") + e.what();
    }
    dumpSource("synthetic134-luajit.lua", source);
    // RIGC_LUAJIT_VERBOSE=FILE logs every trace started, aborted and linked
    // (LuaJIT's -jv), to see what the trace limits do to this character.
    if (const char *log = std::getenv("RIGC_LUAJIT_VERBOSE"); log && *log) {
      std::string start = "require('jit.v').start('" + std::string(log) + (raised_ ? "-raised" : "") + "')";
      if (!run(start.c_str(), "=jit.v", 0, 0, error))
        return "LuaJIT: cannot start jit.v: " + error;
    }
    if (api_->loadbuffer(L_, source.data(), source.size(), "=synthetic134") != 0)
      return "LuaJIT cannot compile the character: " + nameLuaError(source, popError());
    if (api_->pcall(L_, 0, 1, 0) != 0)
      return "LuaJIT: running the chunk: " + popError();
    api_->pushlightuserdata(L_, channels.data());
    if (api_->pcall(L_, 1, 1, 0) != 0)
      return "LuaJIT: binding the channels: " + popError();
    ref_ = api_->ref(L_, LuaJitApi::kRegistryIndex);
    return "";
  }

  void evaluate(std::vector<float> &) {
    api_->rawgeti(L_, LuaJitApi::kRegistryIndex, ref_);
    if (api_->pcall(L_, 0, 0, 0) != 0) {
      std::fprintf(stderr, "LuaJIT: %s\n", popError().c_str());
      std::abort(); // it ran through the check, so this is an engine fault
    }
  }

private:
  bool run(const char *code, const char *name, int nargs, int nresults, std::string &error) {
    if (api_->loadbuffer(L_, code, std::strlen(code), name) != 0 ||
        api_->pcall(L_, nargs, nresults, 0) != 0) {
      error = popError();
      return false;
    }
    return true;
  }
  std::string popError() {
    const char *msg = api_->tolstring(L_, -1, nullptr);
    std::string s = msg ? msg : "(error object is not a string)";
    api_->settop(L_, -2);
    return s;
  }

  bool raised_;
  const LuaJitApi *api_ = nullptr;
  LuaJitApi::State *L_ = nullptr;
  int ref_ = 0;
};

void BM_Synthetic134_LuaJIT(benchmark::State &state) {
  LuaJitPeer peer(false);
  runPeer(state, peer);
}
void BM_Synthetic134_LuaJIT_RaisedTraces(benchmark::State &state) {
  LuaJitPeer peer(true);
  runPeer(state, peer);
}
BENCHMARK(BM_Synthetic134_LuaJIT);
BENCHMARK(BM_Synthetic134_LuaJIT_RaisedTraces);
#endif

//===--- Lua 5.4 ----------------------------------------------------------===//

#ifdef RIGC_HAVE_LUA54
/// Lua 5.4 has no FFI, so the character reads and writes a Lua table of
/// numbers (1-based: plug p is c[p + 1]). Each iteration copies the input
/// channels into it and the output channels out of it, and the copy is timed.
class Lua54Peer {
public:
  ~Lua54Peer() {
    if (L_)
      lua_close(L_);
  }

  std::string prepare(const PeerWorkload &w, std::vector<float> &channels) {
    w_ = &w;
    L_ = luaL_newstate();
    if (!L_)
      return "Lua 5.4: cannot create a state";
    luaL_openlibs(L_);
    std::string source;
    try {
      source = rigc::bench::luaPrelude() + "return function(c)\n" + luaBody(w, 1) + "end\n";
    } catch (const std::exception &e) {
      return std::string("Lua 5.4: ") + e.what();
    }
    dumpSource("synthetic134-lua54.lua", source);
    if (luaL_loadbuffer(L_, source.data(), source.size(), "=synthetic134") != LUA_OK)
      return "Lua 5.4 cannot compile the character: " + nameLuaError(source, popError());
    if (lua_pcall(L_, 0, 1, 0) != LUA_OK)
      return "Lua 5.4: running the chunk: " + popError();
    function_ = luaL_ref(L_, LUA_REGISTRYINDEX);
    // Every plug a float in the table's array part from the start, so the
    // per-frame stores never resize it.
    lua_createtable(L_, static_cast<int>(channels.size()), 0);
    for (size_t p = 0; p < channels.size(); ++p) {
      lua_pushnumber(L_, channels[p]);
      lua_rawseti(L_, -2, static_cast<lua_Integer>(p + 1));
    }
    table_ = luaL_ref(L_, LUA_REGISTRYINDEX);
    return "";
  }

  void evaluate(std::vector<float> &channels) {
    lua_rawgeti(L_, LUA_REGISTRYINDEX, table_);
    for (uint32_t p : w_->inputPlugs) {
      lua_pushnumber(L_, channels[p]);
      lua_rawseti(L_, -2, static_cast<lua_Integer>(p) + 1);
    }
    lua_rawgeti(L_, LUA_REGISTRYINDEX, function_);
    lua_pushvalue(L_, -2);
    if (lua_pcall(L_, 1, 0, 0) != LUA_OK) {
      std::fprintf(stderr, "Lua 5.4: %s\n", popError().c_str());
      std::abort(); // it ran through the check, so this is an engine fault
    }
    for (uint32_t p : w_->outputPlugs) {
      lua_rawgeti(L_, -1, static_cast<lua_Integer>(p) + 1);
      channels[p] = static_cast<float>(lua_tonumber(L_, -1));
      lua_pop(L_, 1);
    }
    lua_pop(L_, 1);
  }

private:
  std::string popError() {
    const char *msg = lua_tostring(L_, -1);
    std::string s = msg ? msg : "(error object is not a string)";
    lua_pop(L_, 1);
    return s;
  }

  const PeerWorkload *w_ = nullptr;
  lua_State *L_ = nullptr;
  int function_ = LUA_NOREF, table_ = LUA_NOREF;
};

void BM_Synthetic134_Lua54(benchmark::State &state) {
  Lua54Peer peer;
  runPeer(state, peer);
}
BENCHMARK(BM_Synthetic134_Lua54);
#endif

} // namespace
