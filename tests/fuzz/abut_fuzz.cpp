// abut_fuzz: a seeded mutation fuzzer of abut's inputs (issue 11, section 2).
//
// It mutates the shipped scenes (scenes/*.json), ground-motion records (an AT2
// record, one- and two-column plain files) and LCP files (Siconos .dat, plain),
// runs `abut run` / `abut lcp` on each mutant in a child process (fork; time and
// memory limits) and flags what bad input must never cause:
//   - a crash (a signal), a time-out, memory beyond the limit;
//   - an exit code other than 0, 1, 2; exit 1 that is not a reported numerical
//     failure (an escaped std::bad_alloc, a JSON library exception);
//   - exit 2 whose message does not name the input file, or says "<api>";
//   - exit 0 of `run` with a non-finite peak, or all peaks zero under a ground
//     motion that is not.
// Mutations are structure-aware for JSON (deep nesting, huge, tiny and
// non-finite numbers, wrong types, duplicate ids, missing and unknown fields,
// long strings, repeated keys, large arrays, truncation) and token-level for
// text (numbers, lines, bytes, truncation).
//
//   abut_fuzz --replay tests/fuzz/corpus         every corpus input, once (ctest fuzz.corpus)
//   abut_fuzz --seed 1 --runs 300                300 mutants (ctest fuzz.short)
//   abut_fuzz --seed 1 --runs 10000 --save DIR   `make fuzz`; failing inputs go to DIR
//
// Exit 0 when nothing was flagged, 1 otherwise (each finding printed).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli/command.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Settings {
  unsigned seed = 1;
  long runs = 0;
  std::string replay, save, work;
  int timeout_s = 20;
  long memory_mb = 1536;
};

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteText(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// ------------------------------------------------------------------ running one input

struct Outcome {
  bool flagged = false;
  std::string what;  // the finding, or how it ended
};

// The arguments that keep every accepted run bounded (the limits are the options
// under test too): a time-out then means a hang, not a long legitimate run.
std::vector<std::string> RunArgs(const fs::path& scene, const fs::path& out) {
  return {"run", scene.string(), "--out", out.string(), "--no-progress", "--no-plots", "--max-steps", "200000",
          "--max-history-values", "4e6"};
}

// Checks the files of a successful run: finite peaks, not all zero under a moving ground.
std::string CheckSuccess(const fs::path& out) {
  json s;
  try {
    s = json::parse(ReadText(out / "summary.json"));
  } catch (const std::exception& e) {
    return std::string("exit 0 with an unreadable summary.json: ") + e.what();
  }
  bool any_nonzero = false;
  for (const auto& [name, st] : s["structures"].items())
    for (const char* q : {"Hx", "Hy", "Mz", "Ux", "Uy", "Rz"}) {
      const json& peak = st[q]["peak"];
      if (!peak.is_number()) return fmt::format("exit 0 with a non-finite peak {}{} ({})", q, name, peak.dump());
      any_nonzero = any_nonzero || peak.get<double>() != 0.0;
    }
  for (const auto& [name, p] : s["pairs"].items())
    for (const char* q : {"N", "T", "penetration"})
      if (!p[q]["peak"].is_number()) return fmt::format("exit 0 with a non-finite peak {} of pair {}", q, name);
  if (!any_nonzero && fs::exists(out / "history.csv")) {
    // All peaks zero: nonsense unless the ground did not move either.
    std::ifstream csv(out / "history.csv");
    std::string header, line;
    std::getline(csv, header);
    std::vector<std::size_t> ag;
    std::size_t col = 0;
    for (std::size_t b = 0, e; b <= header.size(); b = e + 1, ++col) {
      e = header.find(',', b);
      if (e == std::string::npos) e = header.size();
      if (header.compare(b, 2, "ag") == 0) ag.push_back(col);
    }
    while (std::getline(csv, line)) {
      std::vector<double> row;
      std::istringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) row.push_back(std::strtod(cell.c_str(), nullptr));
      for (std::size_t c : ag)
        // Above 1e-150 m/s^2 a zero response is not underflow (u0 = 5e-324 is).
        if (c < row.size() && std::abs(row[c]) > 1e-150)
          return "exit 0 with every peak zero under a non-zero ground motion";
    }
  }
  return "";
}

// Runs `abut ARGS` in a child with the limits; `names` are the file names an
// input error may cite.
Outcome Execute(const std::vector<std::string>& args, const std::vector<std::string>& names, const fs::path& out,
                const Settings& settings, bool is_run) {
  const fs::path err_file = fs::path(settings.work) / "stderr.txt";
  fs::remove_all(out);
  std::cout.flush();
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    rlimit mem{static_cast<rlim_t>(settings.memory_mb) << 20, static_cast<rlim_t>(settings.memory_mb) << 20};
    setrlimit(RLIMIT_AS, &mem);
    alarm(static_cast<unsigned>(settings.timeout_s));
    std::ostringstream o, e;
    const int code = abut::cli::RunMain(args, o, e);
    WriteText(err_file, e.str());
    std::_Exit(code);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string err = fs::exists(err_file) ? ReadText(err_file) : "";
  fs::remove(err_file);
  const std::string message = err.substr(0, 300);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM) return {true, fmt::format("time-out after {:.1f} s", seconds)};
    return {true, fmt::format("crash: signal {} ({})", sig, strsignal(sig))};
  }
  const int code = WEXITSTATUS(status);
  if (usage.ru_maxrss > settings.memory_mb * 1024)
    return {true, fmt::format("memory: {} MB resident", usage.ru_maxrss / 1024)};
  if (code == 2) {
    bool named = false;
    for (const auto& n : names) named = named || err.find(n) != std::string::npos;
    if (!named) return {true, "exit 2 without the file name: " + message};
    if (err.find("<api>") != std::string::npos) return {true, "exit 2 with <api> in the message: " + message};
    return {false, "exit 2"};
  }
  if (code == 1) {
    // `abut lcp` exits 1 quietly when the solver fails; anything else must be a
    // diagnosed numerical failure, not an escaped exception.
    if (err.find("numerical failure") == std::string::npos && !(err.empty() && !is_run))
      return {true, "exit 1 without a numerical failure: " + message};
    return {false, "exit 1"};
  }
  if (code != 0) return {true, fmt::format("exit code {}: {}", code, message)};
  if (is_run) {
    const std::string bad = CheckSuccess(out);
    if (!bad.empty()) return {true, bad};
  }
  return {false, "exit 0"};
}

// ------------------------------------------------------------------ JSON mutations

// Placeholders replaced in the text after dump(): values that cannot be built as
// a json (a number that overflows) or should not be (100000 levels deep: dumping
// it would overflow the fuzzer's own stack).
const char* kDeep = "@@DEEP@@";
const char* kRaw = "@@RAW@@";
const char* kDupKey = "@@DUPKEY@@";

class JsonMutator {
 public:
  explicit JsonMutator(std::mt19937_64& rng) : rng_(rng) {}

  // Mutates `doc` 1..3 times and returns its text.
  std::string Mutate(json doc) {
    raw_.clear();
    depth_ = 0;
    const int n = 1 + Pick(3);
    bool truncate = false;
    for (int i = 0; i < n; ++i) truncate = Apply(doc) || truncate;
    std::string text = doc.dump(Pick(2) == 0 ? -1 : 1);
    Replace(text, fmt::format("\"{}\"", kDeep), std::string(depth_, '[') + std::string(depth_, ']'));
    Replace(text, fmt::format("\"{}\":1", kDupKey), "\"name\":\"a\",\"name\":\"b\"");
    Replace(text, fmt::format("\"{}\": 1", kDupKey), "\"name\":\"a\",\"name\":\"b\"");
    for (const auto& r : raw_) Replace(text, fmt::format("\"{}{}\"", kRaw, r.first), r.second);
    if (truncate && !text.empty()) text.resize(Pick(text.size()));
    return text;
  }

 private:
  std::size_t Pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  template <class T>
  const T& Choose(const std::vector<T>& v) {
    return v[Pick(v.size())];
  }

  static void Replace(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t pos = 0; (pos = text.find(from, pos)) != std::string::npos; pos += to.size())
      text.replace(pos, from.size(), to);
  }

  // Every value's pointer (an iterative walk: the seeds are shallow anyway).
  static std::vector<json::json_pointer> allPointers(const json& doc) {
    std::vector<json::json_pointer> out{json::json_pointer()}, todo{json::json_pointer()};
    while (!todo.empty()) {
      const json::json_pointer p = todo.back();
      todo.pop_back();
      const json& v = doc.at(p);
      if (v.is_object())
        for (const auto& [k, x] : v.items()) out.push_back(p / k), todo.push_back(p / k);
      else if (v.is_array())
        for (std::size_t i = 0; i < v.size(); ++i) out.push_back(p / i), todo.push_back(p / i);
    }
    return out;
  }

  json Raw(const std::string& text) {
    const std::string key = std::to_string(raw_.size());
    raw_[key] = text;
    return json(std::string(kRaw) + key);
  }

  // One mutation; true: truncate the text afterwards.
  bool Apply(json& doc) {
    const auto pointers = allPointers(doc);
    const json::json_pointer p = Choose(pointers);
    json& v = doc[p];
    switch (Pick(12)) {
      case 0:  // deep nesting (past the reader's limit, or far past it)
        depth_ = Choose(std::vector<std::size_t>{65, 1000, 100000});
        v = kDeep;
        break;
      case 1:  // huge, tiny or special numbers
        v = Choose(std::vector<double>{1e308, -1e308, 1e19, 5e9, 1e-300, 5e-324, 0.0, -1.0, 1e-9, 1e5, 2.5e-7});
        break;
      case 2:  // numbers that overflow a double, and non-JSON tokens
        v = Raw(Choose(std::vector<std::string>{"1e400", "-1e400", "NaN", "Infinity", "1e-400", "0x10", "01"}));
        break;
      case 3:  // the wrong type
        v = Choose(std::vector<json>{"x", true, nullptr, json::object(), json::array(), json::array({1, 2}), 3});
        break;
      case 4: {  // duplicate an id: some other string of the document here
        std::vector<json::json_pointer> strings;
        for (const auto& q : pointers)
          if (doc.at(q).is_string()) strings.push_back(q);
        if (!strings.empty()) v = doc.at(Choose(strings));
        break;
      }
      case 5:  // a missing field
        if (!p.empty()) {
          json& parent = doc[p.parent_pointer()];
          if (parent.is_object()) parent.erase(p.back());
          else if (parent.is_array() && !parent.empty()) parent.erase(parent.begin() + static_cast<long>(Pick(parent.size())));
        }
        break;
      case 6:  // a long string
        v = std::string(Choose(std::vector<std::size_t>{1000, 1000000}), 'x');
        break;
      case 7:  // an unknown field, possibly deep
        if (v.is_object()) v["zz_unknown"] = Pick(2) == 0 ? json(1) : (depth_ = 100000, json(kDeep));
        break;
      case 8:  // a repeated key
        if (v.is_object()) v[kDupKey] = 1;
        break;
      case 9:  // scale a number by 10^k
        if (v.is_number()) v = v.get<double>() * std::pow(10.0, static_cast<double>(Pick(41)) - 20.0);
        break;
      case 10:  // a large array: repeat an item, or a long increasing curve
        if (v.is_array() && !v.empty()) {
          const std::size_t n = Choose(std::vector<std::size_t>{2, 1000, 100000});
          if (v[0].is_array() && v[0].size() == 2) {
            json curve = json::array({json::array({0, 0})});
            for (std::size_t i = 1; i < n; ++i) curve.push_back({1e-5 * i, 100.0 + static_cast<double>(i % 7)});
            v = curve;
          } else {
            const json item = v[Pick(v.size())];
            for (std::size_t i = 0; i < std::min<std::size_t>(n, 2000); ++i) v.push_back(item);
          }
        }
        break;
      default:
        return true;  // truncated text
    }
    return false;
  }

  std::mt19937_64& rng_;
  std::map<std::string, std::string> raw_;
  std::size_t depth_ = 0;
};

// ------------------------------------------------------------------ text mutations

std::string MutateText(std::string text, std::mt19937_64& rng) {
  auto pick = [&rng](std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const std::vector<std::string> numbers = {"1e300", "1e-300", "100000000000000", "-1", "0", "nan", "1e400",
                                            "99999999", "5e-324", "2", "inf", "1e14"};
  const int n = 1 + static_cast<int>(pick(3));
  for (int m = 0; m < n && !text.empty(); ++m) {
    switch (pick(6)) {
      case 0:
      case 1: {  // a number token (the first ones, the header, most often)
        std::vector<std::pair<std::size_t, std::size_t>> tokens;
        for (std::size_t i = 0; i < text.size();) {
          if (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' || text[i] == '-') {
            const std::size_t b = i;
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != ',') ++i;
            tokens.emplace_back(b, i - b);
          } else {
            ++i;
          }
        }
        if (tokens.empty()) break;
        const auto [b, len] = tokens[pick(2) == 0 ? pick(std::min<std::size_t>(tokens.size(), 6)) : pick(tokens.size())];
        text.replace(b, len, numbers[pick(numbers.size())]);
        break;
      }
      case 2: {  // delete or repeat a line
        const std::size_t b = text.rfind('\n', pick(text.size()));
        const std::size_t s = b == std::string::npos ? 0 : b + 1;
        const std::size_t e = text.find('\n', s);
        const std::string line = text.substr(s, e == std::string::npos ? std::string::npos : e - s + 1);
        if (pick(2) == 0) text.erase(s, line.size());
        else text.insert(s, line);
        break;
      }
      case 3:  // truncate
        text.resize(pick(text.size()));
        break;
      case 4:  // random bytes
        for (int k = 0; k < 8; ++k) text[pick(text.size())] = static_cast<char>(pick(256));
        break;
      default:  // garbage appended
        text += std::string(pick(2) == 0 ? "\n1 2 3\n" : "\nabc\n");
        break;
    }
  }
  return text;
}

// ------------------------------------------------------------------ seeds

struct Seeds {
  std::vector<json> scenes;
  std::vector<std::string> at2;   // AT2 records
  std::vector<std::string> lcps;  // (text, extension) as "ext|text"
};

// The oscillators' scene with a record file as its ground motion.
json RecordScene(const json& oscillators, const std::string& type, const std::string& file, bool with_dt) {
  json doc = oscillators;
  json g = {{"type", type}, {"file", file}, {"direction", "x"}};
  if (type == "plain") g["in_g"] = true;
  if (with_dt) g["dt"] = 0.01;
  doc["ground_motions"] = json::array({g});
  return doc;
}

Seeds LoadSeeds() {
  Seeds s;
  for (const char* name : {"two-oscillators.json", "liolios-two-buildings.json"}) {
    json doc = json::parse(ReadText(fs::path(ABUT_SOURCE_DIR) / "scenes" / name));
    doc["analysis"]["duration"] = 0.3;  // short runs: a few hundred mutants in seconds
    s.scenes.push_back(doc);
  }
  s.at2.push_back(ReadText(fs::path(ABUT_SHARED_DIR) / "ground-motions" / "elCentro.AT2"));
  for (const char* name : {"lcp_ortiz.dat", "lcp_mmc.dat", "lcp_deudeu.dat", "lcp_CPS_1.dat"})
    s.lcps.push_back("dat|" + ReadText(fs::path(ABUT_SHARED_DIR) / "lcp-cases" / "siconos" / name));
  s.lcps.push_back("txt|3\n2 1 0\n1 2 1\n0 1 2\n-1 -1 -1\n");
  return s;
}

// ------------------------------------------------------------------ modes

int Replay(const Settings& settings) {
  int failures = 0, inputs = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(settings.replay)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const fs::path out = fs::path(settings.work) / "out";
  for (const auto& f : files) {
    const std::string ext = f.extension().string();
    Outcome o;
    if (ext == ".json") {
      o = Execute(RunArgs(f, out), {f.filename().string()}, out, settings, true);
    } else if (ext == ".dat" || ext == ".lcp") {
      o = Execute({"lcp", f.string(), "--max-order", "500"}, {f.filename().string()}, out, settings, false);
    } else {
      continue;  // a record a corpus scene refers to
    }
    ++inputs;
    if (o.flagged) ++failures;
    std::cout << fmt::format("{} {}: {}\n", o.flagged ? "FAIL" : "ok  ", f.filename().string(), o.what);
  }
  std::cout << fmt::format("replayed {} corpus inputs, {} flagged\n", inputs, failures);
  return failures == 0 && inputs > 0 ? 0 : 1;
}

int Fuzz(const Settings& settings) {
  std::mt19937_64 rng(settings.seed);
  const Seeds seeds = LoadSeeds();
  JsonMutator mutator(rng);
  const fs::path work(settings.work), out = work / "out";
  std::map<std::string, int> outcomes;
  int failures = 0;
  auto pick = [&rng](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  for (long k = 0; k < settings.runs; ++k) {
    std::vector<fs::path> files;  // the input's files (the first one is run)
    Outcome o;
    std::vector<std::string> names;
    const std::size_t kind = pick(10);
    if (kind < 6) {  // a scene
      const fs::path f = work / fmt::format("mutant-{}.json", k);
      WriteText(f, mutator.Mutate(seeds.scenes[pick(seeds.scenes.size())]));
      files = {f};
      names = {f.filename().string()};
      o = Execute(RunArgs(f, out), names, out, settings, true);
    } else if (kind < 8) {  // a record under the oscillators
      const int type = static_cast<int>(pick(3));
      const fs::path rec = work / fmt::format("mutant-{}.{}", k, type == 0 ? "AT2" : "txt");
      std::string text;
      if (type == 0) {
        text = seeds.at2[0];
      } else {
        std::ostringstream ss;
        for (int i = 0; i < 200; ++i)
          ss << (type == 2 ? fmt::format("{} ", 0.01 * i) : "") << fmt::format("{}\n", 0.1 * std::sin(0.3 * i));
        text = ss.str();
      }
      WriteText(rec, MutateText(text, rng));
      const bool with_dt = type == 1 || pick(4) == 0;  // sometimes a dt with two columns
      const fs::path f = work / fmt::format("mutant-{}.json", k);
      WriteText(f, RecordScene(seeds.scenes[0], type == 0 ? "at2" : "plain", rec.filename().string(), with_dt).dump(1));
      files = {f, rec};
      names = {f.filename().string(), rec.filename().string()};
      o = Execute(RunArgs(f, out), names, out, settings, true);
    } else {  // an LCP file
      const std::string& seed = seeds.lcps[pick(seeds.lcps.size())];
      const fs::path f = work / fmt::format("mutant-{}.{}", k, seed.substr(0, 3));
      WriteText(f, MutateText(seed.substr(4), rng));
      files = {f};
      names = {f.filename().string()};
      o = Execute({"lcp", f.string(), "--max-order", "500"}, names, out, settings, false);
    }
    ++outcomes[o.flagged ? "flagged" : o.what];
    if (o.flagged) {
      ++failures;
      std::cout << fmt::format("FAIL input {}: {}\n", k, o.what);
      if (!settings.save.empty()) {
        fs::create_directories(settings.save);
        for (const auto& f : files) fs::copy_file(f, fs::path(settings.save) / f.filename(), fs::copy_options::overwrite_existing);
      }
    }
    for (const auto& f : files) fs::remove(f);
  }
  std::cout << fmt::format("seed {}: {} inputs tried, {} flagged;", settings.seed, settings.runs, failures);
  for (const auto& [what, count] : outcomes) std::cout << fmt::format(" {} {}", what, count);
  std::cout << "\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) {
        std::cerr << "abut_fuzz: a value after " << args[i] << "\n";
        std::exit(2);
      }
      return args[++i];
    };
    if (args[i] == "--seed") s.seed = static_cast<unsigned>(std::stoul(value()));
    else if (args[i] == "--runs") s.runs = std::stol(value());
    else if (args[i] == "--replay") s.replay = value();
    else if (args[i] == "--save") s.save = value();
    else if (args[i] == "--work") s.work = value();
    else if (args[i] == "--timeout") s.timeout_s = std::stoi(value());
    else if (args[i] == "--memory-mb") s.memory_mb = std::stol(value());
    else {
      std::cerr << "usage: abut_fuzz (--replay DIR | --seed S --runs N [--save DIR]) [--work DIR] [--timeout S] "
                   "[--memory-mb M]\n";
      return 2;
    }
  }
  if (s.work.empty()) s.work = (fs::temp_directory_path() / fmt::format("abut-fuzz-{}", ::getpid())).string();
  fs::create_directories(s.work);
  const int code = !s.replay.empty() ? Replay(s) : Fuzz(s);
  std::error_code ec;
  fs::remove_all(s.work, ec);
  return code;
}
