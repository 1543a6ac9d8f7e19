#pragma once
// Pupil Remote, the request/reply half of Pupil Capture's network API: a ZMQ REQ socket to
// tcp://HOST:PORT (default 50020) taking one-line commands ("SUB_PORT", "t", "T <time>",
// "R <name>", "r") and answering each with one string.
//
// Never blocks for longer than the timeout: each reply is awaited with zmq_poll in short slices
// (so stop() is honoured quickly). A REQ socket whose reply did not come is stuck in its
// send/receive lockstep, so it is closed and the next request makes a new one ("lazy pirate",
// ZeroMQ guide ch. 4). Used on the tracker's thread only.
#include <zmq.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace fivrs::eyetracking::pupil {

class PupilRemote {
 public:
  // `cancelled` is asked between poll slices; true ends a wait at once.
  PupilRemote(zmq::context_t& context, std::string endpoint, int timeoutMs, std::function<bool()> cancelled);
  ~PupilRemote();
  PupilRemote(const PupilRemote&) = delete;
  PupilRemote& operator=(const PupilRemote&) = delete;

  // The reply, or nullopt (then error() says why: no reply within the timeout, cancelled, a ZMQ
  // error) and the socket is closed.
  std::optional<std::string> request(const std::string& command);
  // A notification, as Pupil Remote takes them: two frames, "notify.<subject>" and the msgpack
  // payload. The reply (Pupil Capture answers "Notification received.") or nullopt as request().
  std::optional<std::string> notify(const std::string& subject, const std::string& payload);
  const std::string& error() const { return error_; }
  // Closes the socket (the next request connects again).
  void close();
  const std::string& endpoint() const { return endpoint_; }
  int timeoutMs() const { return timeoutMs_; }

 private:
  zmq::context_t& context_;
  std::string endpoint_;
  int timeoutMs_;
  std::function<bool()> cancelled_;
  // Sends `frames` as one message and awaits the one-frame reply; `what` names it in errors.
  std::optional<std::string> exchange(const std::string* frames, int count, const std::string& what);

  std::unique_ptr<zmq::socket_t> socket_;
  std::string error_;
};

}  // namespace fivrs::eyetracking::pupil
