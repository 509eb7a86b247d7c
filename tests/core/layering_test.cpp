// Layering (docs/style.md, "Boundaries"): core/ includes only the C++ standard library, Eigen,
// omp.h and core/ headers; render/ never includes GLFW, OSMesa, Dear ImGui or app/ headers; each
// app/ folder includes only the folders below it (sim < io < view < headless, gui) and no
// library its job does not need.
// Scans the #include lines of the source tree (QS_SOURCE_DIR).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = QS_SOURCE_DIR;

// The headers of the C++20 standard library, including the C compatibility <cname> headers.
const std::set<std::string> kStandardHeaders = {
    "algorithm", "any", "array", "atomic", "barrier", "bit", "bitset", "charconv", "chrono",
    "codecvt", "compare", "complex", "concepts", "condition_variable", "coroutine", "deque",
    "exception", "execution", "filesystem", "format", "forward_list", "fstream", "functional",
    "future", "initializer_list", "iomanip", "ios", "iosfwd", "iostream", "istream", "iterator",
    "latch", "limits", "list", "locale", "map", "memory", "memory_resource", "mutex", "new",
    "numbers", "numeric", "optional", "ostream", "queue", "random", "ranges", "ratio", "regex",
    "scoped_allocator", "semaphore", "set", "shared_mutex", "source_location", "span", "sstream",
    "stack", "stdexcept", "stop_token", "streambuf", "string", "string_view", "syncstream",
    "system_error", "thread", "tuple", "type_traits", "typeindex", "typeinfo", "unordered_map",
    "unordered_set", "utility", "valarray", "variant", "vector", "version", "cassert", "cctype",
    "cerrno", "cfenv", "cfloat", "cinttypes", "climits", "clocale", "cmath", "csetjmp",
    "csignal", "cstdarg", "cstddef", "cstdint", "cstdio", "cstdlib", "cstring", "ctime",
    "cuchar", "cwchar", "cwctype"};

struct Include {
  std::string file;  // relative to the source dir
  int line;
  std::string target;  // between the delimiters
  bool angled;         // <...> rather than "..."
};

std::vector<Include> includesUnder(const fs::path& dir) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> out;
  if (!fs::exists(dir)) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".h" || ext == ".hpp" || ext == ".cpp" || ext == ".cc" ||
                                ext == ".inl")) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string text;
    int n = 0;
    while (std::getline(in, text)) {
      ++n;
      std::smatch m;
      if (std::regex_search(text, m, kInclude)) {
        out.push_back({fs::relative(f, kSource).string(), n, m[2].str(), m[1].str() == "<"});
      }
    }
  }
  return out;
}

// core/ may include: the standard library, Eigen, omp.h, and core/ headers that exist.
bool allowedInCore(const Include& inc) {
  if (inc.angled) {
    return kStandardHeaders.count(inc.target) != 0 || inc.target.rfind("Eigen/", 0) == 0 ||
           inc.target == "omp.h";
  }
  return inc.target.rfind("core/", 0) == 0 && fs::exists(kSource / inc.target);
}

// render/ must not include a windowing or context library, the GUI, or the program.
bool allowedInRender(const Include& inc) {
  std::string t = inc.target;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* banned : {"glfw", "osmesa", "imgui"}) {
    if (t.find(banned) != std::string::npos) return false;
  }
  return t.rfind("app/", 0) != 0;
}

// app/ by job (docs/design.md): each folder may include the app/ folders below it and none above,
// and the libraries its job needs. Quoted includes are checked by folder; angled ones by the
// libraries a folder must not see.
struct AppFolder {
  const char* dir;
  std::vector<std::string> may_include;  // quoted-include prefixes
  std::vector<std::string> banned;       // substrings of angled includes (lower case)
};
const std::vector<AppFolder>& appFolders() {
  static const std::vector<AppFolder> f = {
      // No files, no GL: the engine and its own headers only.
      {"app/sim", {"core/", "app/sim/"},
       {"gl", "glfw", "osmesa", "imgui", "vtk", "toml", "stb", "fstream", "filesystem"}},
      // Files: scenarios, checkpoints, the cache, CSV, VTK, PNG (the renderer's plain image).
      {"app/io", {"core/", "app/sim/", "app/io/", "render/image.h", "engine_hash.h"},
       {"gl/", "glfw", "osmesa", "imgui"}},
      // The picture: no window and no context.
      {"app/view", {"core/", "app/sim/", "app/view/", "render/"}, {"glfw", "osmesa", "imgui"}},
      {"app/headless", {"core/", "app/sim/", "app/io/", "app/view/", "app/headless/", "render/"},
       {"glfw", "imgui"}},
      {"app/gui", {"core/", "app/sim/", "app/io/", "app/view/", "app/gui/", "render/"}, {"osmesa"}},
      {"bench",
       {"core/", "app/sim/", "app/io/", "app/view/", "app/headless/", "bench/", "render/", "dist/"},
       {"glfw", "imgui"}},
      // A run shared among processes: the engine and MPI, no files, no picture.
      {"dist", {"core/", "dist/"},
       {"gl", "glfw", "osmesa", "imgui", "vtk", "toml", "stb", "fstream", "filesystem"}},
      // Several runs side by side: child processes of the program, their files and the plots'
      // manifest; no picture of its own.
      {"app/study", {"core/", "app/sim/", "app/io/", "app/study/"}, {"gl", "glfw", "osmesa", "imgui", "vtk"}},
  };
  return f;
}

bool allowedInApp(const AppFolder& folder, const Include& inc) {
  std::string t = inc.target;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (inc.angled) {
    for (const std::string& b : folder.banned) {
      if (t.find(b) != std::string::npos) return false;
    }
    return true;
  }
  for (const std::string& p : folder.may_include) {
    if (inc.target.rfind(p, 0) == 0) return true;
  }
  return false;
}

TEST(Layering, CheckersRejectWhatTheyMust) {
  // The rules themselves, on made-up lines: a checker that accepts everything would pass the
  // scans below vacuously.
  EXPECT_TRUE(allowedInCore({"x", 1, "vector", true}));
  EXPECT_TRUE(allowedInCore({"x", 1, "Eigen/Core", true}));
  EXPECT_TRUE(allowedInCore({"x", 1, "omp.h", true}));
  EXPECT_TRUE(allowedInCore({"x", 1, "core/vec.h", false}));
  EXPECT_FALSE(allowedInCore({"x", 1, "unistd.h", true}));
  EXPECT_FALSE(allowedInCore({"x", 1, "GL/gl.h", true}));
  EXPECT_FALSE(allowedInCore({"x", 1, "vtkSmartPointer.h", true}));
  EXPECT_FALSE(allowedInCore({"x", 1, "app/bench.h", false}));
  EXPECT_FALSE(allowedInCore({"x", 1, "render/gl_context.h", false}));
  EXPECT_FALSE(allowedInCore({"x", 1, "core/no_such_header.h", false}));
  EXPECT_FALSE(allowedInRender({"x", 1, "GLFW/glfw3.h", true}));
  EXPECT_FALSE(allowedInRender({"x", 1, "GL/osmesa.h", true}));
  EXPECT_FALSE(allowedInRender({"x", 1, "imgui.h", false}));
  EXPECT_FALSE(allowedInRender({"x", 1, "app/cli_gui.h", false}));
  EXPECT_TRUE(allowedInRender({"x", 1, "core/state.h", false}));
  EXPECT_TRUE(allowedInRender({"x", 1, "render/gl_context.h", false}));
  const AppFolder& sim = appFolders()[0];
  const AppFolder& io = appFolders()[1];
  const AppFolder& view = appFolders()[2];
  EXPECT_TRUE(allowedInApp(sim, {"x", 1, "core/state.h", false}));
  EXPECT_FALSE(allowedInApp(sim, {"x", 1, "app/io/checkpoint.h", false}));
  EXPECT_FALSE(allowedInApp(sim, {"x", 1, "fstream", true}));
  EXPECT_FALSE(allowedInApp(sim, {"x", 1, "toml++/toml.h", true}));
  EXPECT_TRUE(allowedInApp(io, {"x", 1, "toml++/toml.h", true}));
  EXPECT_FALSE(allowedInApp(io, {"x", 1, "GL/osmesa.h", true}));
  EXPECT_FALSE(allowedInApp(io, {"x", 1, "app/view/scene_builder.h", false}));
  EXPECT_FALSE(allowedInApp(view, {"x", 1, "GLFW/glfw3.h", true}));
  EXPECT_FALSE(allowedInApp(view, {"x", 1, "app/gui/state.h", false}));
  EXPECT_TRUE(allowedInApp(view, {"x", 1, "render/scene.h", false}));
}

TEST(Layering, CoreIncludesOnlyStandardLibraryEigenAndCore) {
  const std::vector<Include> incs = includesUnder(kSource / "core");
  ASSERT_GT(incs.size(), 20u) << "found too few #include lines under " << kSource / "core";
  for (const Include& inc : incs) {
    EXPECT_TRUE(allowedInCore(inc)) << inc.file << ":" << inc.line << " includes "
                                    << (inc.angled ? "<" : "\"") << inc.target
                                    << (inc.angled ? ">" : "\"");
  }
}

TEST(Layering, RenderIncludesNoWindowContextGuiOrApp) {
  for (const Include& inc : includesUnder(kSource / "render")) {
    EXPECT_TRUE(allowedInRender(inc)) << inc.file << ":" << inc.line << " includes "
                                      << inc.target;
  }
}

TEST(Layering, AppFoldersIncludeOnlyTheLayersBelowThem) {
  for (const AppFolder& folder : appFolders()) {
    const std::vector<Include> incs = includesUnder(kSource / folder.dir);
    EXPECT_FALSE(incs.empty()) << folder.dir;
    for (const Include& inc : incs) {
      EXPECT_TRUE(allowedInApp(folder, inc)) << inc.file << ":" << inc.line << " includes "
                                             << (inc.angled ? "<" : "\"") << inc.target
                                             << (inc.angled ? ">" : "\"");
    }
  }
}

}  // namespace
