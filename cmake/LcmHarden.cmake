# cmake -P LcmHarden.cmake FILE: makes one lcm-gen'd C++ header refuse lengths that the
# message cannot hold, before anything is allocated. LCM 1.3.1's decoders trust the wire:
#  - a dynamic array is resized to its length field before a single element is read, so a
#    20-byte message with nranges = 2^31 - 1 allocates 8 GiB (and a negative one throws
#    std::length_error out of decode());
#  - a string's length is checked against the bytes left but not against 0 or below, and
#    assign(p, length - 1) then throws std::length_error.
# Every element takes at least one byte on the wire and every string at least its '\0', so
# these checks refuse nothing a real encoder makes (test/lcmtypes/hostile_lengths_test.cc).
file(READ "${FILE}" text)
# this->ranges.resize(this->nranges);  ->  a check on nranges, then the resize.
string(REGEX REPLACE
  "\n([ ]*)this->([A-Za-z0-9_]+)\\.resize\\(this->([A-Za-z0-9_]+)\\);"
  "\n\\1if(this->\\3 < 0 || this->\\3 > maxlen - pos) return -1;  // marblebot: LcmHarden\n\\1this->\\2.resize(this->\\3);"
  text "${text}")
# if(__node_len__ > maxlen - pos) return -1;  ->  also refuse lengths below 1.
string(REGEX REPLACE
  "if\\((__[A-Za-z0-9_]+_len__) > maxlen - pos\\) return -1;"
  "if(\\1 < 1 || \\1 > maxlen - pos) return -1;  // marblebot: LcmHarden"
  text "${text}")
file(WRITE "${FILE}" "${text}")
