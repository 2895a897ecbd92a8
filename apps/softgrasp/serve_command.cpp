#include "serve_command.hpp"

#include <signal.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/grasp/grip_sweep.hpp"
#include "softgrasp/io/json_fields.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "softgrasp/io/view_document.hpp"
#include "web_bundle.hpp"
// last: <resolv.h> (through httplib.h) defines the macro _res, a parameter name inside Eigen
#include <httplib.h>

namespace softgrasp::cli {
namespace {

using json = nlohmann::json;

// Most grip totals in one POST /api/sweep (the library's limit).
constexpr int kMaxSweepPoints = grasp::kMaxGripSweepPoints;

// Set by SIGINT / SIGTERM (async-signal-safe: a plain store).
volatile std::sig_atomic_t g_stop_requested = 0;

void on_stop_signal(int /*signal*/) { g_stop_requested = 1; }

constexpr std::size_t kMaxJobsKept = 64;
constexpr std::size_t kMaxBodyBytes = 1 << 20;

// A request the API refuses: answered 400 with {"error": message}.
struct BadRequest {
  std::string message;
};

[[noreturn]] void bad(std::string message) { throw BadRequest{std::move(message)}; }

double finite_number(const json& j, const std::string& field) {
  if (!j.is_number()) bad(fmt::format("{}: must be a number, got {}", field, io::json_excerpt(j)));
  const double v = j.get<double>();
  if (!std::isfinite(v)) bad(fmt::format("{}: must be finite, got {}", field, io::json_excerpt(j)));
  return v;
}

double positive_number(const json& j, const std::string& field) {
  const double v = finite_number(j, field);
  if (!(v > 0.0)) bad(fmt::format("{}: must be > 0, got {}", field, io::json_excerpt(j)));
  return v;
}

void only_members(const json& j, std::initializer_list<const char*> allowed,
                  const std::string& field) {
  if (!j.is_object())
    bad(fmt::format("{}: must be a JSON object, got {}", field, io::json_excerpt(j)));
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      bad(fmt::format("{}: unknown field \"{}\" (fields: {})", field, key, list));
    }
  }
}

Vec3 vec3(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) {
    bad(fmt::format("{}: must be an array of 3 numbers, got {}", field, io::json_excerpt(j)));
  }
  return {finite_number(j[0], field + "/0"), finite_number(j[1], field + "/1"),
          finite_number(j[2], field + "/2")};
}

json parse_body(const httplib::Request& req) {
  if (req.body.empty()) return json::object();
  json j;
  try {
    j = io::parse_json(req.body, "body");  // nesting bounded: no recursion past 100 levels
  } catch (const InvalidInput& e) {
    bad(e.what());
  }
  if (!j.is_object()) bad(fmt::format("body: must be a JSON object, got {}", j.type_name()));
  return j;
}

// {"position": [x, y, z], "quaternion": [w, x, y, z]} or {"position", "rpy": [r, p, y] (rad,
// fixed axes x, y, z as the scene file's rpy_deg)}.
Eigen::Isometry3d parse_pose(const json& j, const std::string& field) {
  only_members(j, {"position", "quaternion", "rpy"}, field);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.contains("position")) X.translation() = vec3(j["position"], field + "/position");
  if (j.contains("quaternion") && j.contains("rpy")) {
    bad(field + ": give quaternion or rpy, not both");
  }
  if (j.contains("quaternion")) {
    const json& q = j["quaternion"];
    if (!q.is_array() || q.size() != 4) {
      bad(fmt::format("{}/quaternion: must be [w, x, y, z], got {}", field, io::json_excerpt(q)));
    }
    Eigen::Quaterniond quat(finite_number(q[0], field + "/quaternion/0"),
                            finite_number(q[1], field + "/quaternion/1"),
                            finite_number(q[2], field + "/quaternion/2"),
                            finite_number(q[3], field + "/quaternion/3"));
    if (!(quat.norm() > 1e-9)) bad(fmt::format("{}/quaternion: must not be zero", field));
    X.linear() = quat.normalized().toRotationMatrix();
  }
  if (j.contains("rpy")) {
    const Vec3 rpy = vec3(j["rpy"], field + "/rpy");
    X.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  }
  return X;
}

grasp::ModelRequest parse_model(const json& j, const std::string& field) {
  grasp::ModelRequest m;
  try {
    if (j.is_string()) {
      m.model = grasp::parse_model_choice(j.get<std::string>());
    } else if (j.is_object()) {
      only_members(j, {"model", "e_z"}, field);
      if (!j.contains("model") || !j["model"].is_string()) {
        bad(fmt::format("{}/model: must be a model name", field));
      }
      m.model = grasp::parse_model_choice(j["model"].get<std::string>());
      if (j.contains("e_z")) {
        m.e_z = finite_number(j["e_z"], field + "/e_z");
        if (m.e_z < 0.0) bad(fmt::format("{}/e_z: must be >= 0 (m), got {}", field, m.e_z));
      }
    } else {
      bad(fmt::format("{}: must be a model name or {{\"model\", \"e_z\"}}, got {}", field,
                      io::json_excerpt(j)));
    }
  } catch (const InvalidInput& e) {
    bad(fmt::format("{}: {}", field, e.what()));
  }
  // as the scene file: a soft finger with no e_z would be evaluated with e_z = 0 (issue 17)
  if (m.model == grasp::ModelChoice::kSoftFinger && !(j.is_object() && j.contains("e_z"))) {
    bad(fmt::format("{}: sfc needs an e_z (m), e.g. {{\"model\": \"sfc\", \"e_z\": 0.002}}; use "
                    "sfc_fem for the FEM's e_z",
                    field));
  }
  return m;
}

// The scene of an evaluate request: `base` with the request's changes.
grasp::Scene evaluate_scene(const grasp::Scene& base, const json& body) {
  only_members(body, {"dofs", "object_pose", "grip_total", "models", "close"}, "body");
  grasp::Scene s = base;
  const hand::Hand& hand = s.hand;
  if (s.joints.dof_values.size() != hand.num_dofs()) {
    s.joints.dof_values = hand.clamp_to_limits(Eigen::VectorXd::Zero(hand.num_dofs()));
  }
  if (body.contains("dofs")) {
    const json& dofs = body["dofs"];
    if (!dofs.is_object())
      bad(fmt::format("dofs: must be an object, got {}", io::json_excerpt(dofs)));
    for (const auto& [name, value] : dofs.items()) {
      int k = -1;
      try {
        k = hand.dof_index(name);
      } catch (const InvalidInput& e) {
        bad(fmt::format("dofs: {}", e.what()));
      }
      const double v = finite_number(value, "dofs/" + name);
      const hand::Dof& d = hand.dofs()[static_cast<std::size_t>(k)];
      if (v < d.lower || v > d.upper) {
        bad(fmt::format("dofs/{}: {} is outside the limits [{}, {}]", name, v, d.lower, d.upper));
      }
      s.joints.dof_values(k) = v;
    }
  }
  if (body.contains("close") && !body["close"].is_boolean()) {
    bad(fmt::format("close: must be true or false, got {}", io::json_excerpt(body["close"])));
  }
  s.joints.close_until_contact = body.value("close", false);
  if (body.contains("object_pose")) s.object_pose = parse_pose(body["object_pose"], "object_pose");
  if (body.contains("grip_total")) {
    s.grip.total = positive_number(body["grip_total"], "grip_total");
    s.grip.per_link.clear();
  }
  if (body.contains("models")) {
    const json& models = body["models"];
    if (!models.is_array() || models.empty()) {
      bad(fmt::format("models: must be a non-empty array, got {}", io::json_excerpt(models)));
    }
    s.models.clear();
    for (std::size_t i = 0; i < models.size(); ++i) {
      s.models.push_back(parse_model(models[i], fmt::format("models/{}", i)));
    }
  }
  try {
    grasp::validate(s);
  } catch (const InvalidInput& e) {
    bad(e.what());
  }
  return s;
}

std::vector<double> parse_sweep(const json& body) {
  only_members(body, {"forces", "min", "max", "count"}, "body");
  std::vector<double> forces;
  if (body.contains("forces")) {
    if (body.contains("min") || body.contains("max") || body.contains("count")) {
      bad("body: give forces or min/max/count, not both");
    }
    const json& f = body["forces"];
    if (!f.is_array() || f.empty() || f.size() > static_cast<std::size_t>(kMaxSweepPoints)) {
      bad(fmt::format("forces: must be an array of 1 to {} forces (N), got {}", kMaxSweepPoints,
                      f.is_array() ? fmt::format("{} values", f.size()) : io::json_excerpt(f)));
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      forces.push_back(positive_number(f[i], fmt::format("forces/{}", i)));
    }
    return forces;
  }
  if (!body.contains("min") || !body.contains("max") || !body.contains("count")) {
    bad("body: give forces [N, ...] or min, max and count");
  }
  const double lo = positive_number(body["min"], "min");
  const double hi = positive_number(body["max"], "max");
  if (hi < lo) bad(fmt::format("max: must be >= min ({}), got {}", lo, hi));
  const json& c = body["count"];
  if (!c.is_number_integer() || c.get<std::int64_t>() < 1 ||
      c.get<std::int64_t>() > kMaxSweepPoints) {
    bad(fmt::format("count: must be an integer in [1, {}], got {}", kMaxSweepPoints,
                    io::json_excerpt(c)));
  }
  const int n = c.get<int>();
  for (int k = 0; k < n; ++k) {
    forces.push_back(n == 1 ? lo : lo + (hi - lo) * k / static_cast<double>(n - 1));
  }
  return forces;
}

void reply(httplib::Response& res, int status, const json& j) {
  res.status = status;
  // invalid UTF-8 quoted from a request (a key, a parse error's "last read") becomes U+FFFD
  // instead of throwing while the reply is written (that was an HTTP 500)
  res.set_content(j.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

// The evaluations: one worker thread takes jobs from a queue; a newer job of the same kind
// supersedes a queued one. Everything shared is guarded by mutex_.
class ViewServer {
 public:
  enum class Kind { kEvaluate, kSweep };

  struct Job {
    int id = 0;
    Kind kind = Kind::kEvaluate;
    std::string state = "queued";  // queued, running, done, failed, superseded
    std::vector<std::string> progress;
    json result;
    std::string error;
    std::optional<grasp::Scene> scene;
    std::vector<double> forces;  // kSweep
  };

  ViewServer(const grasp::Scene& scene, std::string source, std::ostream& err, bool quiet)
      : latest_(scene), source_(std::move(source)), err_(err), quiet_(quiet) {}

  ~ViewServer() { stop(); }

  void start() { worker_ = std::thread([this] { work(); }); }

  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
  }

  // Queues a job on `scene` (nullopt: the latest accepted scene); returns its id.
  int submit(Kind kind, std::optional<grasp::Scene> scene, std::vector<double> forces = {}) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto job = std::make_shared<Job>();
    job->id = ++last_id_;
    job->kind = kind;
    job->scene = scene ? std::move(scene) : latest_;
    job->forces = std::move(forces);
    for (auto it = queue_.begin(); it != queue_.end();) {
      if ((*it)->kind == kind) {
        (*it)->state = "superseded";
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
    if (kind == Kind::kEvaluate) {
      latest_ = *job->scene;
      latest_job_ = job->id;
    }
    queue_.push_back(job);
    jobs_[job->id] = job;
    while (jobs_.size() > kMaxJobsKept) jobs_.erase(jobs_.begin());
    wake_.notify_all();
    return job->id;
  }

  // Blocks until job `id` has finished; returns its state and error.
  std::pair<std::string, std::string> wait(int id) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::shared_ptr<Job> job = jobs_.at(id);
    finished_.wait(lock, [&] { return job->state != "queued" && job->state != "running"; });
    return {job->state, job->error};
  }

  std::optional<json> job_json(int id) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end()) return std::nullopt;
    const Job& job = *it->second;
    json j = {{"job", job.id},
              {"kind", job.kind == Kind::kEvaluate ? "evaluate" : "sweep"},
              {"state", job.state},
              {"progress", job.progress}};
    if (job.state == "done") j["result"] = job.result;
    if (job.state == "failed") j["error"] = job.error;
    return j;
  }

  // The base of the next request (a copy, taken under the lock).
  grasp::Scene latest_scene() {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
  }

  std::string scene_text() {
    std::lock_guard<std::mutex> lock(mutex_);
    return document_text_;
  }

 private:
  struct ProgressContext {
    ViewServer* server;
    Job* job;
  };

  static void on_progress(void* context, const std::string& line) {
    auto* c = static_cast<ProgressContext*>(context);
    std::lock_guard<std::mutex> lock(c->server->mutex_);
    c->job->progress.push_back(line);
    if (!c->server->quiet_) fmt::print(c->server->err_, "softgrasp serve: job {}: {}\n", c->job->id, line);
  }

  void work() {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (stopping_) return;
        job = queue_.front();
        queue_.pop_front();
        job->state = "running";
      }
      run(*job);
      finished_.notify_all();
    }
  }

  void run(Job& job) {
    ProgressContext context{this, &job};
    const grasp::Scene& scene = *job.scene;
    try {
      const grasp::GraspAnalysis a = grasp::analyze_grasp(scene, on_progress, &context);
      grasp::GripSweep sweep;
      if (job.kind == Kind::kSweep) {
        sweep = grasp::compute_grip_sweep(scene, a, job.forces, on_progress, &context);
      }
      json doc = io::make_view_document(scene, a, {source_, "serve"},
                                        job.kind == Kind::kSweep ? &sweep : nullptr);
      std::lock_guard<std::mutex> lock(mutex_);
      doc["revision"] = ++revision_;
      doc["job"] = job.id;
      document_text_ = doc.dump();
      job.result = std::move(doc);
      job.state = "done";
      if (job.id == latest_job_) {
        // the next request moves joints from where this evaluation left them
        latest_.joints.dof_values = a.detection.dof_values;
        latest_.joints.close_until_contact = false;
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      job.state = "failed";
      job.error = dynamic_cast<const InvalidInput*>(&e) != nullptr
                      ? std::string(e.what())
                      : std::string("internal error: ") + e.what();
      if (!quiet_) fmt::print(err_, "softgrasp serve: job {} failed: {}\n", job.id, job.error);
    }
    job.scene.reset();
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  std::map<int, std::shared_ptr<Job>> jobs_;
  std::deque<std::shared_ptr<Job>> queue_;
  grasp::Scene latest_;
  int latest_job_ = 0;
  int last_id_ = 0;
  int revision_ = 0;
  std::string document_text_;
  bool stopping_ = false;
  std::string source_;
  std::ostream& err_;
  bool quiet_ = false;
  std::thread worker_;
};

void add_routes(httplib::Server& svr, ViewServer& view) {
  // every handler answers within microseconds: the work is the worker's
  auto guarded = [](auto handler) {
    return [handler](const httplib::Request& req, httplib::Response& res) {
      try {
        handler(req, res);
      } catch (const BadRequest& e) {
        reply(res, 400, {{"error", e.message}});
      }
    };
  };
  const std::string page = served_page();
  svr.Get("/", [page](const httplib::Request&, httplib::Response& res) {
    res.set_content(page, "text/html; charset=utf-8");
  });
  svr.Get("/index.html", [page](const httplib::Request&, httplib::Response& res) {
    res.set_content(page, "text/html; charset=utf-8");
  });
  svr.Get(R"(/assets/(.*))", [](const httplib::Request& req, httplib::Response& res) {
    if (req.matches[1] == "viewer.js") {
      res.set_content(std::string(web_viewer_script()), "text/javascript; charset=utf-8");
    } else {
      reply(res, 404, {{"error", fmt::format("no asset \"{}\"", req.matches[1].str())}});
    }
  });
  svr.Get("/api/health", [](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, {{"ok", true}, {"version", SOFTGRASP_VERSION}});
  });
  svr.Get("/api/scene", [&view](const httplib::Request&, httplib::Response& res) {
    res.set_content(view.scene_text(), "application/json");
  });
  svr.Post("/api/evaluate", guarded([&view](const httplib::Request& req, httplib::Response& res) {
             const json body = parse_body(req);
             grasp::Scene scene = evaluate_scene(view.latest_scene(), body);
             const int id = view.submit(ViewServer::Kind::kEvaluate, std::move(scene));
             reply(res, 202, {{"job", id}});
           }));
  svr.Post("/api/sweep", guarded([&view](const httplib::Request& req, httplib::Response& res) {
             const json body = parse_body(req);
             std::vector<double> forces = parse_sweep(body);
             const int id = view.submit(ViewServer::Kind::kSweep, std::nullopt, std::move(forces));
             reply(res, 202, {{"job", id}});
           }));
  svr.Get(R"(/api/job/(.*))", [&view](const httplib::Request& req, httplib::Response& res) {
    const std::string text = req.matches[1].str();
    std::optional<json> j;
    if (!text.empty() && text.size() < 10 &&
        text.find_first_not_of("0123456789") == std::string::npos) {
      j = view.job_json(std::stoi(text));
    }
    if (j) {
      reply(res, 200, *j);
    } else {
      reply(res, 404, {{"error", fmt::format("job: unknown job \"{}\"", text)}});
    }
  });
  svr.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // our own 4xx answers
    const std::string what =
        res.status == 404 ? fmt::format("no such resource: {} {}", req.method, req.path)
        : res.status == 413 ? fmt::format("body: larger than {} bytes", kMaxBodyBytes)
                            : fmt::format("HTTP {} on {} {}", res.status, req.method, req.path);
    reply(res, res.status, {{"error", what}});  // the path may hold invalid UTF-8 (%FF)
  });
  svr.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown exception";
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        reply(res, 500, {{"error", "internal error: " + what}});
      });
}

}  // namespace

CLI::App* add_serve_subcommand(CLI::App& app, ServeArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "serve", "Serve the browser grasp viewer and its JSON API (docs/viewer.md)");
  cmd->add_option("scene", args.scene,
                  "scene file (JSON, docs/scene.md); default: the built-in DLR-style cube grasp");
  cmd->add_option("--port", args.port, "TCP port (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--host", args.host, "address to bind")->capture_default_str();
  cmd->add_flag("--quiet", args.quiet, "no progress lines on stderr");
  return cmd;
}

int run_serve(const ServeArgs& args, std::ostream& out, std::ostream& err) {
  const grasp::Scene scene = args.scene.empty() ? io::builtin_view_scene()
                                                : io::read_scene_file(args.scene);

  // SIGINT and SIGTERM only raise a flag (any thread may take them: libraries such as OpenBLAS
  // start threads before main); a watcher thread stops the server. Handlers restored on return.
  g_stop_requested = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction previous_int {}, previous_term {};
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
  struct RestoreHandlers {
    struct sigaction int_action, term_action;
    ~RestoreHandlers() {
      sigaction(SIGINT, &int_action, nullptr);
      sigaction(SIGTERM, &term_action, nullptr);
    }
  } restore{previous_int, previous_term};

  ViewServer view(scene, args.scene.empty() ? "built-in" : args.scene, err, args.quiet);
  view.start();
  const int first = view.submit(ViewServer::Kind::kEvaluate, scene);
  const auto [state, error] = view.wait(first);
  if (state != "done") throw InvalidInput(error);

  httplib::Server svr;
  svr.set_payload_max_length(kMaxBodyBytes);
  add_routes(svr, view);
  int port = args.port;
  if (port == 0) {
    port = svr.bind_to_any_port(args.host);
  } else if (!svr.bind_to_port(args.host, port)) {
    port = -1;
  }
  if (port < 0) {
    throw InvalidInput(fmt::format("--port: cannot listen on {}:{} (in use, or not an address "
                                   "of this machine)",
                                   args.host, args.port));
  }

  std::atomic<bool> done{false};
  std::thread signal_thread([&] {
    while (!done.load()) {
      // repeated until listen returns: a stop before listen has started is a no-op
      if (g_stop_requested != 0) svr.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  fmt::print(out, "softgrasp serve: listening on http://{}:{}/\n", args.host, port);
  out.flush();
  if (web_bundle_is_placeholder()) {
    fmt::print(err, "softgrasp serve: warning: placeholder viewer (web/dist was missing at build "
                    "time); the API works\n");
  }
  svr.listen_after_bind();
  done = true;
  signal_thread.join();
  view.stop();
  if (!args.quiet) fmt::print(err, "softgrasp serve: stopped\n");
  return kExitOk;
}

}  // namespace softgrasp::cli
