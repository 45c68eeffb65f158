// image_t -> CameraFrame, for marblebot-perception and the tools that feed it frames: a view
// of the message's pixels (valid while the message lives), checked by checkFrame.
#pragma once

#include <marblebot/image_t.hpp>

#include "perception/camera_marbles.h"

namespace marblebot::perception {

CameraFrame frameFromMessage(const image_t& msg);

}  // namespace marblebot::perception
