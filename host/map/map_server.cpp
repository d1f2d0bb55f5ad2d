#include "vlp/map/map_server.h"

#include <httplib.h>

#include <chrono>
#include <cstdlib>
#include <vector>

#include "live_html.h"
#include "vlp/common/error.h"
#include "vlp/map/map_events.h"

namespace vlp::map {
namespace {

using Clock = std::chrono::steady_clock;

// The page may run inline script and style and talk to this server only:
// nothing is fetched from anywhere else, even by mistake.
constexpr const char* kPagePolicy =
    "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:; "
    "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";
// An event stream with nothing new sends a comment this often (finds clients that left).
constexpr auto kKeepAlive = std::chrono::seconds(15);
// Events sent per turn of a stream (the lock is held while their pointers are copied).
constexpr size_t kBatch = 64;

bool IsLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

// The host part of a Host header ("127.0.0.1:8080", "[::1]:8080", "localhost").
std::string HostName(const std::string& header) {
  if (!header.empty() && header[0] == '[') return header.substr(0, header.find(']') + 1);
  return header.substr(0, header.find(':'));
}

std::string SseEvent(const char* event, const std::string& data, uint64_t id = 0) {
  return (id > 0 ? "id: " + std::to_string(id) + "\n" : std::string()) + "event: " + event + "\ndata: " + data + "\n\n";
}

}  // namespace

void ParseHttpEndpoint(const std::string& text, std::string* address, int* port) {
  std::string host = "127.0.0.1", number = text;
  const size_t colon = text.rfind(':');
  if (colon != std::string::npos) {
    host = text.substr(0, colon);
    number = text.substr(colon + 1);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    else if (host.find(':') != std::string::npos)
      throw Error("--http", "'" + text + "': write an IPv6 address in brackets, e.g. [::1]:8080");
    if (host.empty()) throw Error("--http", "'" + text + "': no address before ':'");
  }
  char* end = nullptr;
  const long value = number.empty() ? -1 : std::strtol(number.c_str(), &end, 10);
  if (number.empty() || *end != '\0' || number.find_first_not_of("0123456789") != std::string::npos || value > 65535)
    throw Error("--http", "'" + text + "': expected [ADDR:]PORT with a port 0..65535 (0: any free port)");
  *address = host;
  *port = static_cast<int>(value);
}

MapServer::MapServer(const calib::Calibration& calibration, const MapOptions& options)
    : options_(options),
      site_event_("retry: 2000\n\n" + SseEvent("site", SiteEventData(calibration))),
      server_(std::make_unique<httplib::Server>()) {
  httplib::Server& s = *server_;
  const size_t threads = options_.max_streams + 4;  // the page and HEAD requests while streams run
  s.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  s.set_write_timeout(5, 0);  // a client that reads nothing for 5 s is dropped
  s.set_default_headers({{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}});
  const bool loopback = IsLoopback(options_.address);
  s.set_pre_routing_handler([loopback](const httplib::Request& req, httplib::Response& res) {
    if (req.method != "GET" && req.method != "HEAD") {
      res.status = 405;
      res.set_header("Allow", "GET, HEAD");
      res.set_content("405 method not allowed: the map is read-only (GET, HEAD)\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    // Bound to loopback, a page of another site must not reach the map
    // through a name that resolves to 127.0.0.1 (DNS rebinding).
    if (loopback && !IsLoopback(HostName(req.get_header_value("Host")))) {
      res.status = 403;
      res.set_content("403 forbidden: Host must be a loopback name (localhost, 127.0.0.1, [::1])\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404) res.set_content("404 not found: " + req.path + " (the map serves / and /events)\n", "text/plain");
  });
  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_header("Content-Security-Policy", kPagePolicy);
    res.set_content(kLiveHtml, kLiveHtmlSize, "text/html; charset=utf-8");
  });
  s.Get("/events", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t next = 1;
    const std::string last = req.get_header_value("Last-Event-ID");
    if (!last.empty() && last.find_first_not_of("0123456789") == std::string::npos && last.size() < 20)
      next = std::stoull(last) + 1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (open_streams_ >= options_.max_streams) {
        ++refused_streams_;
        res.status = 503;
        res.set_content("503 too many event streams open\n", "text/plain");
        return;
      }
      ++open_streams_;
    }
    struct State {
      uint64_t next;
      bool site_sent = false;
      Clock::time_point last_write = Clock::now();
    };
    auto state = std::make_shared<State>(State{next});
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, state](size_t, httplib::DataSink& sink) {
          if (!state->site_sent) {
            state->site_sent = true;
            state->last_write = Clock::now();
            return sink.write(site_event_.data(), site_event_.size());
          }
          std::vector<std::shared_ptr<const std::string>> batch;
          bool end = false;
          {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait_for(lock, std::chrono::seconds(1),
                              [&] { return stopping_ || finished_ || last_n_ >= state->next; });
            if (stopping_) return false;
            if (state->next < first_n_) {
              skipped_ += first_n_ - state->next;
              state->next = first_n_;
            }
            for (size_t i = state->next - first_n_; i < history_.size() && batch.size() < kBatch; ++i)
              batch.push_back(history_[i]);
            state->next += batch.size();
            end = finished_ && state->next > last_n_;
          }
          for (const auto& event : batch)
            if (!sink.write(event->data(), event->size())) return false;
          if (!batch.empty()) state->last_write = Clock::now();
          if (end) {
            if (!sink.write(end_event_.data(), end_event_.size())) return false;
            sink.done();
          } else if (batch.empty() && Clock::now() - state->last_write >= kKeepAlive) {
            state->last_write = Clock::now();
            return sink.write(": keep-alive\n\n", 14);
          }
          return true;
        },
        [this](bool) {
          std::lock_guard<std::mutex> lock(mutex_);
          --open_streams_;
          changed_.notify_all();
        });
  });
  port_ = options_.port == 0 ? s.bind_to_any_port(options_.address)
                             : (s.bind_to_port(options_.address, options_.port) ? options_.port : -1);
  if (port_ < 0) {
    throw Error("--http", "cannot listen on " + options_.address + ":" + std::to_string(options_.port) +
                              " (port in use, or not an address of this host)");
  }
  thread_ = std::thread([this] {
    server_->listen_after_bind();
    listen_returned_ = true;
  });
  // Stop() before the loop runs would not end it: wait for it to run.
  while (!server_->is_running() && !listen_returned_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

MapServer::~MapServer() { Stop(); }

std::string MapServer::url() const {
  const bool v6 = options_.address.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + options_.address + "]" : options_.address) + ":" + std::to_string(port_) + "/";
}

void MapServer::TakeFix(const live::LiveFix& fix) {
  // Formatted before the lock; under it only a pointer is moved.
  const uint64_t n = last_n_ + 1;  // last_n_ changes on this thread only
  auto event = std::make_shared<const std::string>(SseEvent("fix", FixEventData(n, fix), n));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    history_.push_back(std::move(event));
    last_n_ = n;
    while (history_.size() > options_.history) {
      history_.pop_front();
      ++first_n_;
    }
  }
  changed_.notify_all();
}

void MapServer::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    end_event_ = SseEvent("end", EndEventData(last_n_));
    finished_ = true;
  }
  changed_.notify_all();
}

void MapServer::Linger(double linger_s, const std::atomic<bool>* stop, double drain_s) {
  const auto stopped = [stop] { return stop != nullptr && stop->load(); };
  const Clock::time_point until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(linger_s));
  while (Clock::now() < until && !stopped()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const Clock::time_point drained =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(drain_s));
  std::unique_lock<std::mutex> lock(mutex_);
  while (open_streams_ > 0 && Clock::now() < drained && !stopped())
    changed_.wait_for(lock, std::chrono::milliseconds(50));
}

void MapServer::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  changed_.notify_all();
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

uint64_t MapServer::events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_n_;
}

uint64_t MapServer::skipped_events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return skipped_;
}

}  // namespace vlp::map
