// A link that can be cut (see link_gate.hpp).
#include "linecrew/dds/link_gate.hpp"

#include <algorithm>

namespace linecrew::dds {

void LinkGate::cut_until(double until) {
  until_ = up_ ? until : std::max(until_, until);
  up_ = false;
}

void LinkGate::update(double now) {
  if (up_ || now < until_) return;
  up_ = true;
  flush();
}

void LinkGate::flush() {
  for (const auto& o : held_out_.outcomes) inner_->send(o);
  for (const auto& q : held_out_.queues) inner_->send(q);
  for (const auto& r : held_out_.crew_requests) inner_->send(r);
  for (const auto& r : held_out_.crew_replies) inner_->send(r);
  for (const auto& s : held_out_.statuses) inner_->send(s);
  held_out_.clear();
}

void LinkGate::send(const agent::TaskQueue& queue) {
  if (up_) return inner_->send(queue);
  held_out_.queues.push_back(queue);
}
void LinkGate::send(const agent::PlannerBeacon& beacon) {
  if (up_) return inner_->send(beacon);
  ++dropped_;
}
void LinkGate::send(const agent::Beacon& beacon) {
  if (up_) return inner_->send(beacon);
  ++dropped_;
}
void LinkGate::send(const agent::TaskOutcome& outcome) {
  if (up_) return inner_->send(outcome);
  held_out_.outcomes.push_back(outcome);
}
void LinkGate::send(const CrewRequest& request) {
  if (up_) return inner_->send(request);
  held_out_.crew_requests.push_back(request);
}
void LinkGate::send(const CrewReply& reply) {
  if (up_) return inner_->send(reply);
  held_out_.crew_replies.push_back(reply);
}
void LinkGate::send(const MissionStatus& status) {
  if (up_) return inner_->send(status);
  held_out_.statuses.assign(1, status);  // keep-last 1
}

void LinkGate::poll(Inbox& inbox) {
  if (up_) {
    // What was held while down arrives first, as a reliable protocol delivers it.
    for (auto& [uav, q] : queues_in_) inbox.queues.push_back(std::move(q));
    queues_in_.clear();
    auto move_all = [](auto& from, auto& to) {
      to.insert(to.end(), std::make_move_iterator(from.begin()),
                std::make_move_iterator(from.end()));
      from.clear();
    };
    move_all(held_in_.outcomes, inbox.outcomes);
    move_all(held_in_.crew_requests, inbox.crew_requests);
    move_all(held_in_.crew_replies, inbox.crew_replies);
    move_all(held_in_.statuses, inbox.statuses);
    move_all(held_in_.rejected, inbox.rejected);
    inner_->poll(inbox);
    return;
  }
  Inbox arrived;
  inner_->poll(arrived);
  dropped_ += arrived.planner_beacons.size() + arrived.beacons.size();
  for (auto& q : arrived.queues) queues_in_[q.uav] = std::move(q);
  for (auto& o : arrived.outcomes) held_in_.outcomes.push_back(std::move(o));
  for (auto& r : arrived.crew_requests) held_in_.crew_requests.push_back(std::move(r));
  for (auto& r : arrived.crew_replies) held_in_.crew_replies.push_back(std::move(r));
  if (!arrived.statuses.empty()) held_in_.statuses.assign(1, arrived.statuses.back());
  for (auto& r : arrived.rejected) held_in_.rejected.push_back(std::move(r));
}

bool LinkGate::wait(std::chrono::nanoseconds timeout) {
  return inner_->wait(timeout);
}

std::size_t LinkGate::matched(Topic topic) {
  return up_ ? inner_->matched(topic) : 0;
}

}  // namespace linecrew::dds
