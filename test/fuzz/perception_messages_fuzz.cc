// libFuzzer: marblebot-perception's handlers (perception/perception_main.cc) on a sequence
// of messages on POSE_TRUTH, SCAN, CAMERA and MARBLE_EVENT: the node's decode
// (decodeMessage), its checks (poseFromMessage, checkScan, checkFrame), the sensor
// pairing, and the whole Pipeline (lines, lidar and camera marbles, fusion, map) on what
// the pairing releases, in the node's order. The configuration expects 20-beam sweeps and
// 16 x 12 frames (a --config can say so), so that whole frames fit in a fuzz input.
#include <map>
#include <marblebot/image_t.hpp>
#include <marblebot/laser_scan_t.hpp>
#include <marblebot/marble_event_t.hpp>
#include <marblebot/pose2d_t.hpp>

#include "common/lcm_node.h"
#include "common/pose_message.h"
#include "common/scan_message.h"
#include "perception/frame_message.h"
#include "perception/pipeline.h"
#include "perception/sensor_pairing.h"
#include "test/fuzz/fuzz_support.h"

namespace mb = marblebot;
namespace pc = marblebot::perception;

namespace {

pc::PipelineConfig fuzzConfig() {
  pc::PipelineConfig config;
  config.expected_beams = 20;
  config.expected_width = 16;
  config.expected_height = 12;
  config.map.width = 100;
  config.map.height = 80;
  config.map.origin = mb::Vec2(-5.0, -4.0);
  return config;
}

class Harness {
 public:
  explicit Harness(const pc::PipelineConfig& config) : pipeline_(config) {}

  void handle(int channel, const std::vector<std::uint8_t>& bytes) {
    switch (channel) {
      case 0: {
        mb::pose2d_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        const auto pose = mb::poseFromMessage(m);
        if (!pose) return;
        pairing_.addPose(m.tick, *pose);
        break;
      }
      case 1: {
        mb::laser_scan_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        pc::Scan scan = mb::fromMessage(m);
        if (pc::checkScan(scan, pipeline_.config())) return;
        if (!pairing_.addScan(m.tick)) return;
        scans_[{pairing_.restarts(), m.tick}] = std::move(scan);
        break;
      }
      case 2: {
        mb::image_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        if (pc::checkFrame(pc::frameFromMessage(m), m.pixel_format, m.data.size(),
                           pipeline_.config()))
          return;
        if (!pairing_.addFrame(m.tick)) return;
        frames_[{pairing_.restarts(), m.tick}] = m;
        break;
      }
      default: {
        mb::marble_event_t m;
        if (!mb::decodeMessage(bytes.data(), bytes.size(), m)) return;
        if (m.collected) (void)pipeline_.fusion().markCollected(mb::Vec2(m.x, m.y));
        return;
      }
    }
    act();
  }

 private:
  using Key = std::pair<std::int64_t, std::int64_t>;

  void act() {
    for (const pc::PairingEvent& e : pairing_.takeEvents()) {
      const Key key{e.stream, e.tick};
      switch (e.action) {
        case pc::PairingEvent::Action::kRestart:
          pipeline_.fusion() = pc::MarbleFusion(pipeline_.config().fusion);
          break;
        case pc::PairingEvent::Action::kDrop:
          scans_.erase(key);
          frames_.erase(key);
          break;
        case pc::PairingEvent::Action::kProcess:
          if (e.sensor == pc::Sensor::kScan) {
            (void)pipeline_.processScan(e.tick, scans_.at(key), e.pose);
            scans_.erase(key);
          } else {
            (void)pipeline_.processFrame(e.tick, pc::frameFromMessage(frames_.at(key)), e.pose);
            frames_.erase(key);
          }
          break;
      }
    }
  }

  pc::Pipeline pipeline_;
  pc::SensorPairing pairing_;
  std::map<Key, pc::Scan> scans_;
  std::map<Key, mb::image_t> frames_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const pc::PipelineConfig config = fuzzConfig();
  Harness harness(config);
  mb::fuzz::forEachMessage(data, size, 4, [&](int channel, const std::vector<std::uint8_t>& bytes) {
    harness.handle(channel, bytes);
  });
  return 0;
}
