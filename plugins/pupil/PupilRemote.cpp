#include "PupilRemote.h"

#include <chrono>

namespace fivrs::eyetracking::pupil {

namespace {
constexpr int kSliceMs = 20;  // how often a wait looks at `cancelled`
}

PupilRemote::PupilRemote(zmq::context_t& context, std::string endpoint, int timeoutMs, std::function<bool()> cancelled)
    : context_(context), endpoint_(std::move(endpoint)), timeoutMs_(timeoutMs), cancelled_(std::move(cancelled)) {}

PupilRemote::~PupilRemote() { close(); }

void PupilRemote::close() {
  if (!socket_) return;
  try {
    socket_->close();
  } catch (const zmq::error_t&) {
  }
  socket_.reset();
}

std::optional<std::string> PupilRemote::request(const std::string& command) {
  return exchange(&command, 1, command.substr(0, command.find(' ')));
}

std::optional<std::string> PupilRemote::notify(const std::string& subject, const std::string& payload) {
  const std::string frames[2] = {"notify." + subject, payload};
  return exchange(frames, 2, frames[0]);
}

std::optional<std::string> PupilRemote::exchange(const std::string* frames, int count, const std::string& what) {
  using Clock = std::chrono::steady_clock;
  try {
    if (!socket_) {
      socket_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::req);
      // Linger 0: an unanswered request must not keep the context (and stop()) waiting.
      socket_->set(zmq::sockopt::linger, 0);
      socket_->set(zmq::sockopt::ipv6, 1);  // also reaches IPv6 hosts; IPv4 as before
      socket_->connect(endpoint_);
    }
    // A REQ socket queues the request while it is not connected yet: this does not block.
    for (int n = 0; n < count; ++n) {
      const auto flags = n + 1 < count ? zmq::send_flags::dontwait | zmq::send_flags::sndmore : zmq::send_flags::dontwait;
      if (!socket_->send(zmq::buffer(frames[n]), flags)) {
        error_ = "cannot send '" + what + "' to " + endpoint_ + " (queue full)";
        close();
        return std::nullopt;
      }
    }
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs_);
    for (;;) {
      if (cancelled_ && cancelled_()) {
        error_ = "stopped";
        close();
        return std::nullopt;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) break;
      zmq::pollitem_t item{static_cast<void*>(*socket_), 0, ZMQ_POLLIN, 0};
      int ready = 0;
      try {
        ready = zmq::poll(&item, 1, std::chrono::milliseconds(std::min<long>(left.count(), kSliceMs)));
      } catch (const zmq::error_t& e) {
        if (e.num() == EINTR) continue;
        throw;
      }
      if (ready <= 0 || !(item.revents & ZMQ_POLLIN)) continue;
      zmq::message_t reply;
      if (!socket_->recv(reply, zmq::recv_flags::dontwait)) continue;
      // Pupil Remote answers with one frame; drop any more so the socket stays in step.
      while (reply.more()) {
        zmq::message_t extra;
        if (!socket_->recv(extra, zmq::recv_flags::dontwait)) break;
        if (!extra.more()) break;
      }
      return reply.to_string();
    }
    error_ = "no answer to '" + what + "' from " + endpoint_ + " within " +
             std::to_string(timeoutMs_) + " ms";
  } catch (const zmq::error_t& e) {
    error_ = std::string("ZeroMQ error talking to ") + endpoint_ + ": " + e.what();
  }
  close();
  return std::nullopt;
}

}  // namespace fivrs::eyetracking::pupil
