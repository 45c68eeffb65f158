// mission_digest LOG: what a whole-chain run must repeat exactly, from its lcm-logger file:
// every MARBLE_EVENT (utime, id, position, remaining) and the final POSE_TRUTH (tick,
// pose to 17 digits), one line each, plus the last MISSION state. Exit 1 on an unreadable
// log or one without POSE_TRUTH.
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/mission_status_t.hpp>
#include <marblebot/pose2d_t.hpp>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mission_digest LOG\n");
    return 2;
  }
  lcm::LogFile log(argv[1], "r");
  if (!log.good()) {
    std::fprintf(stderr, "mission_digest: %s: cannot open the LCM log\n", argv[1]);
    return 1;
  }
  marblebot::pose2d_t last{};
  bool have_pose = false;
  std::string state = "none";
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel == "MARBLE_EVENT") {
      marblebot::marble_event_t m{};
      if (m.decode(e->data, 0, e->datalen) < 0) continue;
      std::printf("MARBLE_EVENT utime %lld id %d at %.17g %.17g collected %d remaining %d\n",
                  static_cast<long long>(m.utime), m.id, m.x, m.y, m.collected ? 1 : 0,
                  m.remaining);
    } else if (e->channel == "POSE_TRUTH") {
      marblebot::pose2d_t p{};
      if (p.decode(e->data, 0, e->datalen) < 0) continue;
      if (!have_pose || p.tick >= last.tick) last = p, have_pose = true;
    } else if (e->channel == "MISSION") {
      marblebot::mission_status_t s{};
      if (s.decode(e->data, 0, e->datalen) >= 0) state = s.state;
    }
  }
  if (!have_pose) {
    std::fprintf(stderr, "mission_digest: %s: no POSE_TRUTH\n", argv[1]);
    return 1;
  }
  std::printf("POSE_TRUTH tick %lld x %.17g y %.17g theta %.17g\n",
              static_cast<long long>(last.tick), last.x, last.y, last.theta);
  std::printf("MISSION %s\n", state.c_str());
  return 0;
}
