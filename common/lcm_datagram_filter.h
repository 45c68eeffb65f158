// Keeps messages a node never subscribes to out of its process, in the kernel.
//
// Every process on an LCM udpm group gets every datagram of the group. liblcm 1.3.1's
// receive thread wakes for each one, reassembles a fragmented message (a CAMERA frame is
// 230 KB, four datagrams) into a buffer of its own, and only then looks for a subscriber,
// dropping it when there is none. So each 10 Hz camera frame cost every node, subscriber
// or not, four wake-ups of its receive thread and 460 KB of copies, and every other
// message a wake-up of every process (docs/benchmarks.md, "The whole chain"). A classic
// BPF socket filter on liblcm's receive socket drops, before the socket queues them:
//  - a whole message (one datagram, magic "LC02") on a channel the node does not
//    subscribe to (the channel name follows the 8-byte LCM header);
//  - every datagram of a fragmented message (magic "LC03", bigger than one datagram)
//    when the node subscribes to no channel that carries such messages (CAMERA, MAP: see
//    carriesLargeMessages); fragments after the first carry no channel name.
// Anything else (not LCM) is kept, for liblcm to count. A node with a regex subscription
// gets no filter. The bus, the channels and what every subscriber gets are unchanged
// (DESIGN.md's channels, one group).
#pragma once

#include <set>
#include <string>
#include <vector>

namespace marblebot {

// The port of a udpm:// URL (LCM's default 7667 when it names none); -1 for other URLs.
int udpmPort(const std::string& url);

// This process's IPv4 UDP sockets bound to `port` (file descriptors), from /proc/self/fd.
std::set<int> udpSocketsOnPort(int port);

// True when messages on `channel` may need more than one datagram (image_t on CAMERA,
// occupancy_grid_t on MAP).
bool carriesLargeMessages(const std::string& channel);
// True for a channel name that is no LCM regex (letters, digits, '_' and '-').
bool isPlainChannel(const std::string& channel);

// Attaches the filter that keeps only `channels` (plain names) and, with
// `keep_fragments`, every fragment, to socket `fd`. False when the kernel refused (the node
// then keeps the cost: nothing is lost either way).
bool keepOnlyLcmChannels(int fd, const std::vector<std::string>& channels, bool keep_fragments);
// Removes it: every datagram is queued again.
bool removeLcmFilter(int fd);
// Datagrams the kernel dropped for socket `fd`: the filter's, and any of a full receive
// buffer (SO_MEMINFO); -1 when it cannot tell.
long socketDrops(int fd);

}  // namespace marblebot
