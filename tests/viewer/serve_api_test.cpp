// The HTTP API of `softgrasp serve` (docs/viewer.md) against the real executable on --port 0,
// through httplib::Client: health, scene, the page and its script, evaluations that change the
// grasp, every 4xx, the server still answering after them, and a clean stop on SIGTERM.

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

extern char** environ;

namespace {

using json = nlohmann::json;
using ::testing::HasSubstr;

// The real server on a free port of 127.0.0.1: the built-in DLR-style cube grasp with coarse pads.
class Server {
 public:
  Server() {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fd[0]);
    std::string exe = SOFTGRASP_EXECUTABLE;
    std::vector<std::string> args = {
        exe, "serve", std::string(SOFTGRASP_SOURCE_DIR) + "/tests/viewer/data/dlr_cube_coarse.json",
        "--port", "0", "--quiet"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
      throw std::runtime_error("cannot start " + exe);
    }
    posix_spawn_file_actions_destroy(&actions);
    close(fd[1]);
    out_ = fd[0];
    first_line_ = read_line(std::chrono::seconds(120));
    const std::regex re(R"(softgrasp serve: listening on http://127\.0\.0\.1:(\d+)/)");
    std::smatch m;
    if (std::regex_match(first_line_, m, re)) port_ = std::stoi(m[1]);
  }
  ~Server() {
    if (pid_ > 0 && !stopped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
  }
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  int port() const { return port_; }
  const std::string& first_line() const { return first_line_; }

  // SIGTERM, then the exit status (-1 when it did not exit within 20 s).
  int terminate() {
    kill(pid_, SIGTERM);
    for (int i = 0; i < 200; ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        stopped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return -1;
  }

 private:
  std::string read_line(std::chrono::seconds timeout) {
    std::string line;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      char c = 0;
      if (read(out_, &c, 1) != 1) break;
      if (c == '\n') return line;
      line += c;
    }
    return line;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  int port_ = -1;
  bool stopped_ = false;
  std::string first_line_;
};

class ServeApi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new Server(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override {
    ASSERT_GT(server_->port(), 0) << "first line: " << server_->first_line();
  }

  static httplib::Client client() {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(30, 0);
    return c;
  }

  static json get_json(const std::string& path, int expected_status = 200) {
    auto r = client().Get(path.c_str());
    if (!r) return {{"transport_error", httplib::to_string(r.error())}};
    EXPECT_EQ(r->status, expected_status) << path << ": " << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/json") << path;
    return json::parse(r->body);
  }

  // POST; returns (status, body as JSON).
  static std::pair<int, json> post(const std::string& path, const std::string& body) {
    auto r = client().Post(path.c_str(), body, "application/json");
    if (!r) return {-1, json{{"transport_error", httplib::to_string(r.error())}}};
    return {r->status, json::parse(r->body)};
  }

  // Polls the job until it has finished (60 s at most).
  static json wait_job(int id) {
    json j;
    for (int i = 0; i < 600; ++i) {
      j = get_json("/api/job/" + std::to_string(id));
      const std::string state = j.value("state", "");
      if (state != "queued" && state != "running") return j;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return j;
  }

  static Server* server_;
};

Server* ServeApi::server_ = nullptr;

TEST_F(ServeApi, HealthSceneAndPage) {
  const json h = get_json("/api/health");
  EXPECT_EQ(h["ok"], true);
  EXPECT_TRUE(h["version"].is_string());

  const json s = get_json("/api/scene");
  EXPECT_EQ(s["format"], "softgrasp.view");
  EXPECT_EQ(s["version"], 1);
  EXPECT_GE(s["revision"].get<int>(), 1);
  EXPECT_EQ(s["contacts"].size(), 2u);

  auto page = client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_THAT(page->get_header_value("Content-Type"), HasSubstr("text/html"));
  EXPECT_THAT(page->body, HasSubstr("<script src=\"/assets/viewer.js\"></script>"));
  EXPECT_THAT(page->body, ::testing::Not(HasSubstr("<!--SOFTGRASP_")));
  auto script = client().Get("/assets/viewer.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_THAT(script->get_header_value("Content-Type"), HasSubstr("javascript"));
  EXPECT_FALSE(script->body.empty());
}

TEST_F(ServeApi, OpeningAFingerChangesTheQuality) {
  const json before = get_json("/api/scene");
  const double eps_before = before["models"][3]["quality"]["l1"]["epsilon"];
  EXPECT_GT(eps_before, 0.0);  // the closed pinch is force closure with finite-area contacts

  // f0's base joint to its lower limit: the finger swings away from the cube (dlr_hand.hpp:
  // positive values close), only f1 still touches
  double lower = 0.0;
  for (const json& d : before["hand"]["dofs"]) {
    if (d["name"] == "f0_base") lower = d["min"];
  }
  const auto [status, accepted] =
      post("/api/evaluate", json{{"dofs", {{"f0_base", lower}}}}.dump());
  ASSERT_EQ(status, 202) << accepted;
  const json job = wait_job(accepted["job"].get<int>());
  ASSERT_EQ(job["state"], "done") << job.dump().substr(0, 400);
  EXPECT_FALSE(job["progress"].empty());  // analyze_grasp's progress lines
  const json& after = job["result"];
  EXPECT_EQ(after["contacts"].size(), 1u);
  for (const json& m : after["models"]) {
    // one contact cannot hold the cube: not force closure, ε = 0
    ASSERT_FALSE(m["quality"].is_null()) << m["reason"];
    EXPECT_EQ(m["quality"]["l1"]["epsilon"].get<double>(), 0.0) << m["model"];
    EXPECT_FALSE(m["quality"]["l1"]["force_closure"].get<bool>());
  }
  EXPECT_DOUBLE_EQ(after["hand"]["dofs"][0]["value"].get<double>(), lower);
  // /api/scene is the newest finished evaluation
  const json now = get_json("/api/scene");
  EXPECT_GT(now["revision"].get<int>(), before["revision"].get<int>());
  EXPECT_EQ(now["contacts"].size(), 1u);

  // close again: both fingers touch and the quality is back (the same DLR pinch: closing
  // from the new start lands on the cube again, to the detection tolerance)
  const auto [s2, a2] = post("/api/evaluate", R"({"close": true, "models": ["finite_area"]})");
  ASSERT_EQ(s2, 202) << a2;
  const json closed = wait_job(a2["job"].get<int>());
  ASSERT_EQ(closed["state"], "done") << closed.dump().substr(0, 400);
  EXPECT_EQ(closed["result"]["contacts"].size(), 2u);
  ASSERT_EQ(closed["result"]["models"].size(), 1u);
  EXPECT_GT(closed["result"]["models"][0]["quality"]["l1"]["epsilon"].get<double>(), 0.0);
}

TEST_F(ServeApi, SweepReEvaluatesAtTheGivenForces) {
  const auto [status, accepted] = post("/api/sweep", R"({"forces": [2, 8]})");
  ASSERT_EQ(status, 202) << accepted;
  const json job = wait_job(accepted["job"].get<int>());
  ASSERT_EQ(job["state"], "done") << job.dump().substr(0, 400);
  EXPECT_EQ(job["result"]["sweep"]["normal_force"], json::array({2.0, 8.0}));
}

TEST_F(ServeApi, BadRequestsAre4xxAndTheServerKeepsRunning) {
  struct Case {
    std::string path, body, message;
  };
  const std::vector<Case> cases = {
      {"/api/evaluate", R"({"dofs": {"f9_base": 0.1}})", "unknown dof 'f9_base'"},
      {"/api/evaluate", R"({"dofs": {"f0_base": 3.0}})", "dofs/f0_base: 3 is outside the limits"},
      {"/api/evaluate", R"({"dofs": {"f0_base": "x"}})", "dofs/f0_base: must be a number"},
      {"/api/evaluate", R"({"models": ["rigid"]})", "models/0"},
      {"/api/evaluate", R"({"models": [{"model": "sfc", "e_z": -1}]})", "models/0/e_z"},
      // sfc without its e_z: refused as the scene file and the CLI refuse it (was e_z = 0)
      {"/api/evaluate", R"({"models": ["sfc"]})", "models/0: sfc needs an e_z"},
      {"/api/evaluate", R"({"models": [{"model": "sfc"}]})", "models/0: sfc needs an e_z"},
      {"/api/evaluate", R"({"dofs": )", "body: malformed JSON"},
      {"/api/evaluate", R"({"grip_total": 1e999})", "body: malformed JSON"},  // overflows
      {"/api/evaluate", R"({"grip_total": -2})", "grip_total: must be > 0"},
      {"/api/evaluate", R"({"object_pose": {"position": [0, 0]}})", "object_pose/position"},
      {"/api/evaluate", R"({"object_pose": {"quaternion": [0, 0, 0, 0]}})", "must not be zero"},
      {"/api/evaluate", R"({"close": 1})", "close: must be true or false"},
      {"/api/evaluate", R"({"dfos": {}})", "unknown field \"dfos\""},
      {"/api/evaluate", R"([1, 2])", "body: must be a JSON object"},
      {"/api/sweep", R"({"min": 1, "max": 10, "count": 21})",
       "count: must be an integer in [1, 20]"},
      {"/api/sweep", R"({"forces": [1, 0]})", "forces/1: must be > 0"},
      {"/api/sweep", R"({"min": 1})", "give forces"},
      // 70 000 levels (200 KB): used to kill the server (a recursive dump on the error path)
      {"/api/evaluate", "{\"dofs\": " + std::string(70000, '[') + std::string(70000, ']') + "}",
       "body: JSON nested deeper than 100 levels"},
      // invalid UTF-8 in a key: a 400 with the bytes replaced, not a 500
      {"/api/evaluate", "{\"\xff\xfe\": 1}", "body: malformed JSON"},
      // a long value is cut in the message
      {"/api/evaluate", "{\"close\": \"" + std::string(100000, 'x') + "\"}",
       "close: must be true or false, got \"xxx"},
  };
  for (const Case& c : cases) {
    const auto [status, body] = post(c.path, c.body);
    EXPECT_EQ(status, 400) << c.body;
    ASSERT_TRUE(body.contains("error")) << body;
    EXPECT_THAT(body["error"].get<std::string>(), HasSubstr(c.message)) << c.body;
    EXPECT_EQ(body["error"].get<std::string>().find('\n'), std::string::npos);
    EXPECT_LT(body["error"].get<std::string>().size(), 300u) << c.path;
  }
  json j = get_json("/api/job/99999", 404);
  EXPECT_THAT(j["error"].get<std::string>(), HasSubstr("unknown job \"99999\""));
  j = get_json("/api/job/abc", 404);
  EXPECT_THAT(j["error"].get<std::string>(), HasSubstr("unknown job"));
  j = get_json("/api/nothing", 404);
  EXPECT_THAT(j["error"].get<std::string>(), HasSubstr("no such resource: GET /api/nothing"));
  j = get_json("/assets/other.js", 404);
  EXPECT_THAT(j["error"].get<std::string>(), HasSubstr("no asset"));
  // still answering
  EXPECT_EQ(get_json("/api/health")["ok"], true);
}

TEST_F(ServeApi, StopsCleanlyOnSigterm) {
  EXPECT_EQ(get_json("/api/health")["ok"], true);
  EXPECT_EQ(server_->terminate(), 0);
  EXPECT_FALSE(client().Get("/api/health"));  // nobody listens any more
}

}  // namespace
