// The HTTP request path as far as the project's own code goes: raw request
// bytes (request line, query, headers, body, multipart, chunked) are handed
// to httplib's request processing on an httplib::Server that HttpServer has
// installed its hooks and routes on, with no socket: the stream reads the
// input and collects the answers. Behind it, Services on an in-memory SQLite
// store with one seeded scene and one queued plan (no worker runs it).
// The server is built once (its routes' regexes are slow to compile); before
// each input, everything an input made is removed again and the seeds are
// made anew if it removed them, so every input meets the same state but for
// ids and sequence numbers. In the input, sc_ and pl_ followed by 32 'x'
// stand for the seeded scene's and plan's ids (same length, so
// Content-Length holds). The first byte picks the configuration: bit 0
// bearer auth (token "fuzz-token", and "fuzz-read" with read scope), bit 1
// CORS for one origin. Up to four requests an input (keep-alive). A 5xx
// other than 503 is a finding: it means an exception escaped a handler.
// An import that would read a mesh or labelmap is skipped: decomposing even
// a cube takes seconds under ASan, and fuzz_import_manifest, fuzz_mesh and
// fuzz_nifti cover that work; the upload's parts and manifest are covered here.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>

#include <spdlog/spdlog.h>
#include <unistd.h>

#include "fuzz_support.h"
#include "server/http/auth.h"
#include "server/http/http_server.h"
#include "server/jobs/job_service.h"
#include "server/process/log.h"
#include "server/process/metrics.h"
#include "server/scenes/scene_registry.h"
#include "server/store/store.h"

using namespace mirsplan;
using namespace mirsplan::server;
using fuzz::finding;

namespace {

constexpr std::size_t kMaxRequests = 4;
constexpr std::size_t kMaxAnswerBytes = 1 << 20;  // then the stream stops taking writes
const std::string kScenePlaceholder = "sc_" + std::string(32, 'x');
const std::string kPlanPlaceholder = "pl_" + std::string(32, 'x');

class FuzzStream : public httplib::Stream {
 public:
  explicit FuzzStream(std::string in) : in_(std::move(in)) {}
  bool is_readable() const override { return pos_ < in_.size(); }
  bool is_writable() const override { return out_.size() < kMaxAnswerBytes; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, in_.size() - pos_);
    std::memcpy(ptr, in_.data() + pos_, n);
    pos_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    out_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 40000;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 8080;
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  const std::string& out() const { return out_; }

 private:
  std::string in_;
  std::size_t pos_ = 0;
  std::string out_;
};

// httplib's request processing (protected) without its accept loop.
class FuzzServer : public httplib::Server {
 public:
  bool process(httplib::Stream& stream, bool& connection_closed) {
    return process_request(stream, false, connection_closed, nullptr);
  }
};

// The status of the answer that starts at `from`, after any 100 Continue.
int status_at(const std::string& out, std::size_t from) {
  if (out.compare(from, 13, "HTTP/1.1 100 ") == 0) {
    const std::size_t end = out.find("\r\n\r\n", from);
    if (end == std::string::npos) return 100;
    from = end + 4;
  }
  if (out.size() < from + 12 || out.compare(from, 9, "HTTP/1.1 ") != 0) return 0;
  return std::atoi(out.substr(from + 9, 3).c_str());
}

// The token file is read once, from /dev/shm, and removed at once.
const Authenticator& authenticator() {
  static const Authenticator auth = [] {
    char path[] = "/dev/shm/mirsplan-fuzz-tokens-XXXXXX";
    const int fd = mkstemp(path);
    if (fd < 0) finding("cannot create the token file");
    const std::string text = "fuzz-token\nfuzz-read read\n";
    const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::close(fd);
    Authenticator a;
    try {
      if (written) a = Authenticator::from_file(path);
    } catch (...) {
      ::unlink(path);
      throw;
    }
    ::unlink(path);
    if (!a.enabled()) finding("cannot write the token file");
    return a;
  }();
  return auth;
}

// SceneRegistry is gaining a cache limit; either constructor works.
template <typename Registry = SceneRegistry>
std::unique_ptr<Registry> make_registry(Store& store) {
  if constexpr (std::is_constructible_v<Registry, Store&, std::size_t>)
    return std::make_unique<Registry>(store, std::size_t{64} << 20);
  else
    return std::make_unique<Registry>(store);
}

class World {
 public:
  World() {
    config.port = 0;
    config.workers = 1;
    config.queue_limit = 4;
    config.max_plans_per_token = 2;
    config.max_wait_seconds = 0;  // no worker runs a plan: ?wait= would wait in vain
    config.max_body_bytes = 16384;
    config.max_scene_points = 4000;
    config.data_dir = ":memory:";
    config.no_web = true;
    auto listener = std::make_unique<FuzzServer>();
    server_ = listener.get();
    http_ = std::make_unique<HttpServer>(services_, std::move(listener));
  }

  // The state every input starts from, with the configuration `flags` picks.
  void prepare(std::uint8_t flags) {
    auth_ = authenticator();  // the seeds are always made with the token
    for (const StoredJob& p : store_->list_jobs({}, 0, 1000)) {
      if (p.id == plan_id) continue;
      jobs_.cancel(p.id);
      store_->delete_finished_job(p.id);
    }
    for (const StoredScene& scene : store_->list_scenes(0, 1000)) {
      if (scene.id == scene_id) continue;
      store_->delete_scene(scene.id);
      scenes_->remove(scene.id);
    }
    if (scene_id.empty() || !store_->scene_exists(scene_id)) {
      scene_id = seed("/v1/scenes",
                      R"({"name":"cubes","objects":[{"name":"liver","stiffness":2,"points":)"
                      R"([[0,0,0],[10,0,0],[0,10,0],[10,10,0],[0,0,10],[10,0,10],[0,10,10],)"
                      R"([10,10,10]]},{"name":"kidney","stiffness":5,"max_penetration":1.5,)"
                      R"("points":[[20,0,0],[30,0,0],[20,10,0],[30,10,0],[20,0,10],[30,0,10],)"
                      R"([20,10,10],[30,10,10]]}]})");
    }
    const auto plan = plan_id.empty() ? std::nullopt : store_->get_job(plan_id);
    if (!plan || plan->status != api::PlanState::queued || plan->scene_id != scene_id) {
      if (plan) {
        jobs_.cancel(plan_id);
        store_->delete_finished_job(plan_id);
      }
      plan_id = seed("/v1/plans", R"({"scene_id":")" + scene_id +
                                      R"(","entry_point":[15,5,60],"start":[15,5,12],)"
                                      R"("goal":[25,5,-5],"steps":20})");
    }
    if (!(flags & 1)) auth_ = Authenticator();
    config.cors_origins.clear();
    if (flags & 2) config.cors_origins = {"https://ui.example"};
  }

  FuzzServer& server() { return *server_; }
  std::string scene_id, plan_id;

 private:
  // POSTs a JSON body; returns the id from the answer's Location.
  std::string seed(const std::string& path, const std::string& body) {
    FuzzStream stream("POST " + path +
                      " HTTP/1.1\r\nHost: fuzz\r\nAuthorization: Bearer fuzz-token\r\n"
                      "Content-Type: application/json\r\nContent-Length: " +
                      std::to_string(body.size()) + "\r\n\r\n" + body);
    bool closed = false;
    server_->process(stream, closed);
    const std::string& out = stream.out();
    const std::size_t at = out.find("Location: ");
    const int status = status_at(out, 0);
    if ((status != 201 && status != 202) || at == std::string::npos)
      finding("seeding " + path + " failed:\n" + out);
    const std::string location = out.substr(at + 10, out.find("\r\n", at) - at - 10);
    return location.substr(location.rfind('/') + 1);
  }

  ServerConfig config;  // HttpServer reads cors_origins (and auth_) per request
  std::unique_ptr<Store> store_ = open_sqlite_store(":memory:");
  std::unique_ptr<SceneRegistry> scenes_ = make_registry(*store_);
  JobService jobs_{*store_, *scenes_, {1, 600, 4, 2, 30, 3, "fuzz"}};
  Metrics metrics_;
  Connections connections_{1};
  Authenticator auth_;
  Services services_{config, *store_, *scenes_, jobs_, metrics_, connections_, auth_, nullptr};
  FuzzServer* server_ = nullptr;
  std::unique_ptr<HttpServer> http_;
};

bool contains(const std::string& text, const std::string& part, bool ignore_case = false) {
  const auto same = [ignore_case](char a, char b) {
    return ignore_case ? std::tolower(static_cast<unsigned char>(a)) ==
                             std::tolower(static_cast<unsigned char>(b))
                       : a == b;
  };
  return std::search(text.begin(), text.end(), part.begin(), part.end(), same) != text.end();
}

bool imports_a_file(const std::string& input) {
  if (!contains(input, "scenes:import")) return false;
  for (const char* suffix : {".stl", ".obj", ".ply", ".nii"})
    if (contains(input, suffix, true)) return true;
  return false;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The request log is written (its JSON form, the more code) but not shown.
  configure_logging("json");
  spdlog::set_level(spdlog::level::off);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string input = fuzz::text_of(data + 1, size - 1);
  if (imports_a_file(input)) return -1;  // not added to the corpus
  static World world;
  world.prepare(data[0]);
  replace_all(input, kScenePlaceholder, world.scene_id);
  replace_all(input, kPlanPlaceholder, world.plan_id);
  FuzzStream stream(std::move(input));
  bool closed = false;
  for (std::size_t i = 0; i < kMaxRequests && stream.is_readable() && !closed; ++i) {
    const std::size_t from = stream.out().size();
    const bool kept = world.server().process(stream, closed);
    const int status = status_at(stream.out(), from);
    if (status >= 500 && status != 503)
      finding("answer " + std::to_string(status) + ":\n" + stream.out().substr(from, 2000));
    if (!kept) break;
  }
  return 0;
}
