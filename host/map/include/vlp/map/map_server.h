// The live map of `vlp live --http [ADDR:]PORT` (docs/live-map.md): an HTTP
// server on its own threads (cpp-httplib) serving one self-contained page
// (host/map/web/live.html, compiled in) and the run as Server-Sent Events.
// As a live::FixSink it never blocks the pipeline: TakeFix formats the
// event and appends it to a bounded history under a short lock; each client
// reads the history at its own pace, and one that falls behind the history
// skips the events it lost (counted). Read-only: GET and HEAD only.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "vlp/calib/calibration_file.h"
#include "vlp/live/fix_sink.h"

namespace httplib {
class Server;
}

namespace vlp::map {

struct MapOptions {
  std::string address = "127.0.0.1";  // loopback unless told otherwise
  int port = 0;                       // 0: a free port (see MapServer::port())
  size_t history = 20000;             // fix events kept for late or slow clients
  size_t max_streams = 8;             // concurrent /events clients; more get 503
};

// `--http [ADDR:]PORT`: "8080", "127.0.0.1:8080", "0.0.0.0:8080", "[::1]:8080".
// Throws vlp::Error("--http: ...") for anything else.
void ParseHttpEndpoint(const std::string& text, std::string* address, int* port);

class MapServer : public live::FixSink {
 public:
  // Binds at once (vlp::Error "--http: cannot listen on ADDR:PORT" if it
  // cannot) and serves until Stop() or destruction.
  MapServer(const calib::Calibration& calibration, const MapOptions& options);
  ~MapServer() override;
  MapServer(const MapServer&) = delete;
  MapServer& operator=(const MapServer&) = delete;

  int port() const { return port_; }
  std::string url() const;  // http://ADDR:PORT/

  void TakeFix(const live::LiveFix& fix) override;
  void Finish() override;  // queues the `end` event

  // After Finish: serve for linger_s more seconds (cut short by *stop), then
  // wait at most drain_s for the connected event streams to have sent `end`.
  void Linger(double linger_s, const std::atomic<bool>* stop, double drain_s = 2.0);
  void Stop();

  uint64_t events() const;          // fix events so far
  uint64_t skipped_events() const;  // not sent to a client that fell behind the history
  uint64_t refused_streams() const { return refused_streams_; }

 private:
  class Stream;
  void Serve();

  MapOptions options_;
  std::string site_event_;  // the `site` event, SSE text
  std::unique_ptr<httplib::Server> server_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> listen_returned_{false};

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::shared_ptr<const std::string>> history_;  // SSE text of fix events first_n_..
  uint64_t first_n_ = 1;
  uint64_t last_n_ = 0;
  bool finished_ = false;
  bool stopping_ = false;
  std::string end_event_;
  size_t open_streams_ = 0;
  uint64_t skipped_ = 0;
  std::atomic<uint64_t> refused_streams_{0};
};

}  // namespace vlp::map
