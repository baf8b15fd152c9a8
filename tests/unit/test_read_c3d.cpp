#include "core/io/read_c3d.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

// ---------------------------------------------------------------------------------------------------------
// A small C3D writer for synthetic files with known content (written from the c3d.org specification).

struct C3dSpec {
  int processor = 84;  // 84 Intel, 85 DEC, 86 SGI/MIPS
  bool is_float = true;
  double int_scale = 0.1;  // mm per integer step (integer files)
  int frames = 10;
  int markers = 3;
  int analog_channels = 0;
  int analog_samples = 1;  // per point frame
  double rate = 100;
  std::vector<std::string> labels;  // default M1.. (written as "P<i>")
  std::string units = "mm";
  std::string y_screen = "+Z";
  bool write_y_screen = true;
  // Frame count as written in POINT:FRAMES (default: frames); header first/last frame (default 1..frames).
  int frames_param = -2;       // -2: frames
  int header_last = -1;        // -1: frames
  std::vector<int> trial_end;  // TRIAL:ACTUAL_END_FIELD words (empty: not written); start is 1, 0
  int data_start_param = -1;   // -1: the real block
  int header_data_start = -1;  // -1: the real block
  int used_param = -1;         // -1: markers
  bool labels_without_description_byte = false;
  // Sample content in mm; an invalid sample gets residual -1.
  std::function<double(int f, int m, int axis)> value = [](int f, int m, int axis) {
    return 100.0 * (m + 1) + 10.0 * axis + 0.5 * f;
  };
  std::function<bool(int f, int m)> invalid = [](int, int) { return false; };
};

struct Writer {
  int proc;
  std::vector<std::uint8_t> bytes;
  void u8(int v) { bytes.push_back(static_cast<std::uint8_t>(v)); }
  void i16(int v) {
    const auto w = static_cast<std::uint16_t>(v);
    if (proc == 86) {
      u8(w >> 8), u8(w & 0xff);
    } else {
      u8(w & 0xff), u8(w >> 8);
    }
  }
  void f32(double v) {
    std::uint32_t bits;
    if (proc == 85) {
      // DEC F_floating is IEEE × 4 with the 16-bit halves swapped.
      const float ieee = static_cast<float>(v * 4.0);
      std::memcpy(&bits, &ieee, 4);
      if (v == 0) bits = 0;
      u8(bits >> 16 & 0xff), u8(bits >> 24), u8(bits & 0xff), u8(bits >> 8 & 0xff);
      return;
    }
    const float f = static_cast<float>(v);
    std::memcpy(&bits, &f, 4);
    if (proc == 86) {
      u8(bits >> 24), u8(bits >> 16 & 0xff), u8(bits >> 8 & 0xff), u8(bits & 0xff);
    } else {
      u8(bits & 0xff), u8(bits >> 8 & 0xff), u8(bits >> 16 & 0xff), u8(bits >> 24);
    }
  }
  void put16_at(std::size_t at, int v) {
    Writer w{proc, {}};
    w.i16(v);
    bytes[at] = w.bytes[0], bytes[at + 1] = w.bytes[1];
  }
  void pad_to_block() {
    while (bytes.size() % 512) u8(0);
  }
};

// One parameter's raw encoding.
struct Param {
  int group;
  std::string name;
  int type;
  std::vector<int> dims;
  std::vector<std::uint8_t> data;  // already encoded
  bool description_byte = true;
};

std::vector<std::uint8_t> encode_i16(int proc, const std::vector<int>& v) {
  Writer w{proc, {}};
  for (int x : v) w.i16(x);
  return w.bytes;
}
std::vector<std::uint8_t> encode_f32(int proc, double v) {
  Writer w{proc, {}};
  w.f32(v);
  return w.bytes;
}
Param text_param(int group, const std::string& name, const std::vector<std::string>& items, int width) {
  Param p{group, name, -1, {width, static_cast<int>(items.size())}, {}};
  for (const auto& s : items) {
    std::string padded = s;
    padded.resize(width, ' ');
    p.data.insert(p.data.end(), padded.begin(), padded.end());
  }
  return p;
}

std::vector<std::uint8_t> build_c3d(const C3dSpec& s) {
  const int proc = s.processor;
  std::vector<std::string> labels = s.labels;
  if (labels.empty())
    for (int m = 0; m < s.markers; ++m) labels.push_back("P" + std::to_string(m + 1));
  const int analog_per_frame = s.analog_channels * s.analog_samples;
  const double scale = s.is_float ? -s.int_scale : s.int_scale;

  std::vector<Param> params;
  const int used = s.used_param >= 0 ? s.used_param : s.markers;
  params.push_back({1, "USED", 2, {}, encode_i16(proc, {used})});
  params.push_back({1, "SCALE", 4, {}, encode_f32(proc, scale)});
  params.push_back({1, "RATE", 4, {}, encode_f32(proc, s.rate)});
  params.push_back(
      {1, "FRAMES", 2, {}, encode_i16(proc, {s.frames_param == -2 ? s.frames : s.frames_param})});
  params.push_back({1, "DATA_START", 2, {}, {}});  // patched below
  params.push_back(text_param(1, "UNITS", {s.units}, static_cast<int>(s.units.size())));
  if (s.write_y_screen) {
    params.push_back(text_param(1, "X_SCREEN", {"+X"}, 2));
    params.push_back(text_param(1, "Y_SCREEN", {s.y_screen}, 2));
  }
  for (std::size_t start = 0, k = 1; start < labels.size() || k == 1; start += 255, ++k) {
    std::vector<std::string> chunk(labels.begin() + start,
                                   labels.begin() + std::min(labels.size(), start + 255));
    Param p = text_param(1, k == 1 ? "LABELS" : "LABELS" + std::to_string(k), chunk, 16);
    p.description_byte = !s.labels_without_description_byte;
    params.push_back(p);
    if (start + 255 >= labels.size()) break;
  }
  params.push_back({2, "USED", 2, {}, encode_i16(proc, {s.analog_channels})});
  params.push_back({2, "RATE", 4, {}, encode_f32(proc, s.rate * s.analog_samples)});
  if (!s.trial_end.empty()) {
    params.push_back({3, "ACTUAL_START_FIELD", 2, {2}, encode_i16(proc, {1, 0})});
    params.push_back({3, "ACTUAL_END_FIELD", 2, {2}, encode_i16(proc, s.trial_end)});
  }

  // Parameter section: groups then parameters, chained by their offset words.
  Writer body{proc, {}};
  std::size_t data_start_at = 0;
  const std::vector<std::pair<int, std::string>> groups = {{1, "POINT"}, {2, "ANALOG"}, {3, "TRIAL"}};
  for (const auto& [id, name] : groups) {
    body.u8(static_cast<int>(name.size()));
    body.u8(-id);
    body.bytes.insert(body.bytes.end(), name.begin(), name.end());
    body.i16(3);
    body.u8(0);
  }
  for (const auto& p : params) {
    body.u8(static_cast<int>(p.name.size()));
    body.u8(p.group);
    body.bytes.insert(body.bytes.end(), p.name.begin(), p.name.end());
    std::size_t data_size = p.name == "DATA_START" ? 2 : p.data.size();
    body.i16(static_cast<int>(2 + 2 + p.dims.size() + data_size + (p.description_byte ? 1 : 0)));
    body.u8(p.type);
    body.u8(static_cast<int>(p.dims.size()));
    for (int d : p.dims) body.u8(d);
    if (p.name == "DATA_START" && p.group == 1) {
      data_start_at = body.bytes.size();
      body.i16(0);
    } else {
      body.bytes.insert(body.bytes.end(), p.data.begin(), p.data.end());
    }
    if (p.description_byte) body.u8(0);
  }
  body.u8(0), body.u8(0);  // terminator
  const int param_blocks = static_cast<int>((4 + body.bytes.size() + 511) / 512);
  const int data_block = 2 + param_blocks;

  Writer w{proc, {}};
  w.u8(2), w.u8(0x50);
  w.i16(s.markers);
  w.i16(analog_per_frame);
  w.i16(1);
  w.i16(s.header_last >= 0 ? s.header_last : s.frames);
  w.i16(0);
  w.f32(scale);
  w.i16(s.header_data_start >= 0 ? s.header_data_start : data_block);
  w.i16(s.analog_samples);
  w.f32(s.rate);
  w.pad_to_block();
  w.u8(1), w.u8(0x50), w.u8(param_blocks), w.u8(proc);
  const std::size_t body_at = w.bytes.size();
  w.bytes.insert(w.bytes.end(), body.bytes.begin(), body.bytes.end());
  w.put16_at(body_at + data_start_at, s.data_start_param >= 0 ? s.data_start_param : data_block);
  w.pad_to_block();

  for (int f = 0; f < s.frames; ++f) {
    for (int m = 0; m < s.markers; ++m) {
      const bool bad = s.invalid(f, m);
      for (int a = 0; a < 3; ++a) {
        const double v = bad ? 0.0 : s.value(f, m, a);
        if (s.is_float)
          w.f32(v);
        else
          w.i16(static_cast<int>(std::lround(v / s.int_scale)));
      }
      if (s.is_float)
        w.f32(bad ? -1.0 : 2.0);
      else
        w.i16(bad ? -1 : (0x0300 | 2));  // camera mask 3, residual 2
    }
    for (int a = 0; a < analog_per_frame; ++a) {
      if (s.is_float)
        w.f32(12345.0);  // analog values that would corrupt the points if not skipped
      else
        w.i16(12345);
    }
  }
  w.pad_to_block();
  return w.bytes;
}

bool has_warning(const Take& t, const std::string& part) {
  for (const auto& w : t.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

std::string warnings_of(const Take& t) {
  std::string s;
  for (const auto& w : t.warnings) s += w + "\n";
  return s;
}

// ---------------------------------------------------------------------------------------------------------
// Synthetic files: every format decodes to the same metres.

TEST(ReadC3d, IntelFloatValuesLabelsRateAndMetres) {
  C3dSpec spec;
  spec.labels = {"Anna:LFHD", "Anna:RFHD", "Anna:C7"};
  const auto bytes = build_c3d(spec);
  auto r = read_c3d(bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Take& t = *r;
  EXPECT_EQ(t.format, "c3d");
  EXPECT_EQ(t.frame_count(), 10);
  EXPECT_EQ(t.marker_count(), 3);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"Anna:LFHD", "Anna:RFHD", "Anna:C7"}));
  EXPECT_EQ(t.subject, "Anna");
  EXPECT_DOUBLE_EQ(t.fps, 100.0);
  EXPECT_EQ(t.source_unit, "mm");
  EXPECT_EQ(t.source_up_axis, 'z');
  // Frame 4, marker 2: 300 + 10·axis + 2 mm.
  EXPECT_NEAR(t.positions(4, 6), 0.302, kFloatTakeM);
  EXPECT_NEAR(t.positions(4, 7), 0.312, kFloatTakeM);
  EXPECT_NEAR(t.positions(4, 8), 0.322, kFloatTakeM);
  EXPECT_TRUE((t.valid == 1).all());
  EXPECT_TRUE(t.warnings.empty()) << warnings_of(t);
}

TEST(ReadC3d, AllSixProcessorAndDataFormatsAgree) {
  C3dSpec base;
  base.frames = 7;
  base.markers = 4;
  base.invalid = [](int f, int m) { return f == 3 && m == 1; };
  base.value = [](int f, int m, int a) { return -800.0 + 123.4 * m + 37.5 * a + 2.5 * f; };
  base.int_scale = 0.1;  // every value is a multiple of 0.1 mm, so integer files are exact
  std::vector<Take> takes;
  for (int proc : {84, 85, 86}) {
    for (bool is_float : {true, false}) {
      C3dSpec s = base;
      s.processor = proc;
      s.is_float = is_float;
      auto r = read_c3d(build_c3d(s));
      ASSERT_TRUE(r.ok()) << proc << " " << is_float << ": " << r.error().message;
      EXPECT_DOUBLE_EQ(r->fps, 100.0) << proc;
      EXPECT_EQ(r->valid(3, 1), 0) << proc << " " << is_float;
      EXPECT_EQ(r->positions(3, 3), 0.0);
      EXPECT_NEAR(r->positions(6, 9), (-800.0 + 123.4 * 3 + 2.5 * 6) / 1000, 1e-6) << proc << " " << is_float;
      EXPECT_NEAR(r->positions(6, 11), (-800.0 + 123.4 * 3 + 75 + 2.5 * 6) / 1000, 1e-6)
          << proc << " " << is_float;
      takes.push_back(std::move(r).value());
    }
  }
  for (std::size_t i = 1; i < takes.size(); ++i) {
    EXPECT_EIGEN_NEAR(takes[i].positions, takes[0].positions, 1e-6);
    EXPECT_TRUE((takes[i].valid == takes[0].valid).all());
    EXPECT_EQ((takes[i].valid == 0).count(), 1);
  }
}

TEST(ReadC3d, AnalogSamplesBetweenFramesAreSkipped) {
  for (bool is_float : {true, false}) {
    C3dSpec s;
    s.is_float = is_float;
    s.analog_channels = 3;
    s.analog_samples = 4;
    s.frames = 20;
    auto r = read_c3d(build_c3d(s));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->frame_count(), 20);
    EXPECT_NEAR(r->positions(19, 0), (100.0 + 9.5) / 1000, 1e-7);  // float32 storage
    EXPECT_NEAR(r->positions(19, 5), (200.0 + 20 + 9.5) / 1000, 1e-7);
    EXPECT_TRUE(r->warnings.empty()) << warnings_of(*r);
  }
}

TEST(ReadC3d, IntegerResidualWordMarksInvalidSamples) {
  C3dSpec s;
  s.is_float = false;
  s.invalid = [](int f, int m) { return m == 0 && f % 2 == 0; };
  s.value = [](int, int, int) { return 50.0; };
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok());
  for (int f = 0; f < 10; ++f) {
    EXPECT_EQ(r->valid(f, 0), f % 2 == 0 ? 0 : 1) << f;
    EXPECT_NEAR(r->positions(f, 0), f % 2 == 0 ? 0.0 : 0.05, 1e-7) << f;  // scale 0.1 as float32
    EXPECT_EQ(r->valid(f, 1), 1);
  }
  EXPECT_FALSE(r->positions.array().isNaN().any());
}

TEST(ReadC3d, UnitsAndUpAxisConvertToMetresZUp) {
  C3dSpec s;
  s.units = "cm";
  s.y_screen = "+Y";
  s.value = [](int, int, int a) { return a == 0 ? 1.0 : a == 1 ? 2.0 : 3.0; };
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->source_unit, "cm");
  EXPECT_EQ(r->source_up_axis, 'y');
  // Y up (x, y, z) cm -> Z up (x, -z, y) m: +90° about X.
  EXPECT_NEAR(r->positions(0, 0), 0.01, kFloatTakeM);
  EXPECT_NEAR(r->positions(0, 1), -0.03, kFloatTakeM);
  EXPECT_NEAR(r->positions(0, 2), 0.02, kFloatTakeM);

  s.units = "m";
  s.y_screen = "+Z";
  r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->source_unit, "m");
  EXPECT_NEAR(r->positions(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(r->positions(0, 2), 3.0, 1e-12);

  s.write_y_screen = false;  // Vicon's default: Z up
  r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->source_up_axis, 'z');
  EXPECT_NEAR(r->positions(0, 2), 3.0, 1e-12);
}

TEST(ReadC3d, MoreThan255MarkersUseLabels2) {
  C3dSpec s;
  s.markers = 300;
  s.frames = 3;
  for (int m = 0; m < 300; ++m) s.labels.push_back("mk" + std::to_string(m));
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->marker_count(), 300);
  EXPECT_EQ(r->labels[0], "mk0");
  EXPECT_EQ(r->labels[254], "mk254");
  EXPECT_EQ(r->labels[255], "mk255");
  EXPECT_EQ(r->labels[299], "mk299");
  EXPECT_NEAR(r->positions(2, 3 * 299), (100.0 * 300 + 1.0) / 1000,
              30 * kFloatTakeM);  // float rounding at 30 m
  EXPECT_TRUE(r->warnings.empty()) << warnings_of(*r);
}

TEST(ReadC3d, LabelCountDisagreeingWithUsedWarnsAndNamesTheRest) {
  C3dSpec s;
  s.markers = 4;
  s.labels = {"A", "B"};
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->labels, (std::vector<std::string>{"A", "B", "M003", "M004"}));
  EXPECT_TRUE(has_warning(*r, "C3D: POINT:LABELS has 2 entries but POINT:USED is 4")) << warnings_of(*r);

  s.labels = {"A", "B", "C", "D", "E", "F"};
  r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->labels, (std::vector<std::string>{"A", "B", "C", "D"}));
  EXPECT_TRUE(has_warning(*r, "POINT:LABELS has 6 entries but POINT:USED is 4")) << warnings_of(*r);
}

TEST(ReadC3d, ParameterWithoutDescriptionLengthByteIsRead) {
  C3dSpec s;
  s.labels = {"Hip", "Knee", "Ankle"};
  s.labels_without_description_byte = true;  // as in mocap36.c3d; ANALOG parameters follow
  s.analog_channels = 2;
  s.analog_samples = 2;
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->labels, (std::vector<std::string>{"Hip", "Knee", "Ankle"}));
  EXPECT_NEAR(r->positions(9, 0), 0.1045, kFloatTakeM);  // analog skip still right: ANALOG:USED was found
  EXPECT_TRUE(r->warnings.empty()) << warnings_of(*r);
}

TEST(ReadC3d, FramesOverflowUsesTrialFieldsOrHeader) {
  C3dSpec s;
  s.markers = 1;
  s.frames = 70000;     // beyond 16 bits
  s.frames_param = -1;  // 65535 as written by Vicon
  s.header_last = 65535;
  s.trial_end = {70000 & 0xffff, 70000 >> 16};
  s.value = [](int f, int, int a) { return a == 0 ? f * 0.01 : 0.0; };
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frame_count(), 70000);
  EXPECT_NEAR(r->positions(69999, 0), 0.69999, 1e-6);  // 699.99 mm

  // Without TRIAL fields, the header's first/last frame (1..500) gives the count.
  C3dSpec h;
  h.frames = 500;
  h.frames_param = -1;
  r = read_c3d(build_c3d(h));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frame_count(), 500);
  EXPECT_TRUE(has_warning(*r, "POINT:FRAMES is 65535")) << warnings_of(*r);
}

TEST(ReadC3d, DataStartZeroFallsBackToTheHeaderOrFails) {
  C3dSpec s;
  s.data_start_param = 0;
  auto r = read_c3d(build_c3d(s));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NEAR(r->positions(9, 0), 0.1045, kFloatTakeM);
  EXPECT_TRUE(has_warning(*r, "POINT:DATA_START is 0")) << warnings_of(*r);

  s.header_data_start = 0;
  r = read_c3d(build_c3d(s));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_EQ(r.error().message.rfind("C3D: POINT:DATA_START is 0", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find("header's data-start word is 0"), std::string::npos) << r.error().message;
}

TEST(ReadC3d, AbsurdFrameCountIsRefusedNamingTheSection) {
  C3dSpec s;
  s.frames = 5;
  s.markers = 41;
  s.frames_param = 30000;
  const auto bytes = build_c3d(s);
  auto r = read_c3d(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(
      r.error().message.find("C3D: POINT:FRAMES says 30000 frames of 41 markers but the data section holds"),
      std::string::npos)
      << r.error().message;

  // POINT:USED far larger than the data: the same refusal (no allocation of 30000 markers).
  C3dSpec u;
  u.used_param = 30000;
  r = read_c3d(build_c3d(u));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(r.error().message.find("frames of 30000 markers"), std::string::npos) << r.error().message;
}

TEST(ReadC3d, EmptyGarbageAndShortInputGiveTheRightCodes) {
  auto r = read_c3d(ByteView{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kEmptyInput);

  std::vector<std::uint8_t> garbage(2048);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 7919 % 251);
  garbage[1] = 0x4f;
  r = read_c3d(garbage);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kUnsupportedFormat);
  EXPECT_EQ(r.error().message.rfind("C3D: ", 0), 0u);

  std::vector<std::uint8_t> short_file = {2, 0x50, 1, 0};
  r = read_c3d(short_file);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(r.error().message.find("header"), std::string::npos) << r.error().message;

  // A header whose parameter block lies beyond the end of the file.
  std::vector<std::uint8_t> no_params(512, 0);
  no_params[0] = 9, no_params[1] = 0x50;
  r = read_c3d(no_params);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(r.error().message.find("parameter section"), std::string::npos) << r.error().message;

  // A file with no points.
  C3dSpec s;
  s.used_param = 0;
  r = read_c3d(build_c3d(s));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kEmptyInput);
}

TEST(ReadC3d, TruncatedSyntheticFileReadsCompleteFramesWithAWarning) {
  C3dSpec s;
  s.frames = 100;
  auto bytes = build_c3d(s);
  const std::size_t frame_bytes = 3 * 16;
  const std::size_t data_start = bytes.size() - ((100 * frame_bytes + 511) / 512) * 512;
  bytes.resize(data_start + 70 * frame_bytes + 5);  // 70 complete frames and a piece
  auto r = read_c3d(bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frame_count(), 70);
  EXPECT_NEAR(r->positions(69, 0), (100 + 34.5) / 1000.0, kFloatTakeM);
  EXPECT_TRUE(has_warning(*r, "read the 70 complete frames")) << warnings_of(*r);

  bytes.resize(data_start + 10);  // not one frame
  r = read_c3d(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(r.error().message.find("0 complete frames"), std::string::npos) << r.error().message;
}

TEST(ReadC3d, LooksLikeC3dChecksTheKey) {
  EXPECT_TRUE(looks_like_c3d(build_c3d(C3dSpec{})));
  const std::string trc = "PathFileType\t4\t(X/Y/Z)\tx.trc\n" + std::string(600, ' ');
  EXPECT_FALSE(looks_like_c3d(ByteView(reinterpret_cast<const std::uint8_t*>(trc.data()), trc.size())));
  EXPECT_FALSE(looks_like_c3d(ByteView{}));
}

// ---------------------------------------------------------------------------------------------------------
// The conformance set and the dance archives. Expected positions were decoded independently (a short
// python struct reader, by hand) from the same bytes.

Take read_file_ok(const std::string& path) {
  auto r = read_c3d(::keypose::testing::read_bytes(path));
  EXPECT_TRUE(r.ok()) << path << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Take{};
}

TEST(ReadC3dConformance, Eb015PcIntegerAndSgiRealGiveTheSamePoints) {
  KEYPOSE_REQUIRE_FILE(pi_path, "conformance/Eb015pi.c3d");
  KEYPOSE_REQUIRE_FILE(sr_path, "conformance/Eb015sr.c3d");
  const Take pi = read_file_ok(pi_path);
  const Take sr = read_file_ok(sr_path);
  ASSERT_EQ(pi.frame_count(), 450);
  ASSERT_EQ(sr.frame_count(), 450);
  ASSERT_EQ(pi.marker_count(), 26);
  EXPECT_EQ(pi.labels, sr.labels);
  EXPECT_EQ(pi.labels[0], "RFT1");
  EXPECT_EQ(pi.labels[3], "LFT1");
  EXPECT_DOUBLE_EQ(pi.fps, 50.0);
  EXPECT_DOUBLE_EQ(sr.fps, 50.0);
  EXPECT_EQ(pi.source_up_axis, 'z');
  // The integer file's scale is 1/12 mm; the real file stores integer × scale rounded to float32, whose
  // half-ulp at 2.25 m is 1.2e-4 mm. They agree to 1e-3 mm (1/83 of a scale step; measured 1.02e-4 mm).
  const double scale_m = 0.0833333358 / 1000;
  EXPECT_EIGEN_NEAR(pi.positions, sr.positions, 0.012 * scale_m);
  EXPECT_GT((pi.positions - sr.positions).cwiseAbs().maxCoeff(), 0.0);  // two decodings, not one copied
  EXPECT_TRUE((pi.valid == sr.valid).all());
  EXPECT_EQ((pi.valid == 0).count(), 226);
  // Frame 225, RFT1 (python: 2779 × 0.08333 = 231.5833 mm, 820.9167, 37.4167).
  EXPECT_NEAR(pi.positions(225, 0), 0.2315833, 1e-6);
  EXPECT_NEAR(pi.positions(225, 1), 0.8209167, 1e-6);
  EXPECT_NEAR(pi.positions(225, 2), 0.0374167, 1e-6);
  // The file's LABELS lists 48 names for 26 points: kept the first 26, with a warning.
  EXPECT_TRUE(has_warning(pi, "POINT:LABELS has 48 entries but POINT:USED is 26")) << warnings_of(pi);
}

TEST(ReadC3dConformance, PlugInC3dDecFormat) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/PlugInC3D.c3d");
  const Take t = read_file_ok(path);
  EXPECT_EQ(t.frame_count(), 281);
  EXPECT_EQ(t.marker_count(), 86);
  EXPECT_DOUBLE_EQ(t.fps, 60.0);  // a DEC float in the parameters
  EXPECT_EQ(t.labels[0], "RKNE");
  EXPECT_EQ(t.labels[1], "RTOE");
  EXPECT_EQ(t.subject, "42798");
  // Frame 140, RKNE, integer data × the DEC-float scale 0.0966493 (python: 1292.1040, 150.8695, 576.4162 mm).
  EXPECT_NEAR(t.positions(140, 0), 1.2921040, 1e-6);
  EXPECT_NEAR(t.positions(140, 1), 0.1508695, 1e-6);
  EXPECT_NEAR(t.positions(140, 2), 0.5764162, 1e-6);
  EXPECT_EQ(t.valid(140, 0), 1);
}

TEST(ReadC3dConformance, DanceWithDataStartZeroIsReadFromTheHeader) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/Dance.c3d");
  const Take t = read_file_ok(path);
  EXPECT_EQ(t.frame_count(), 499);  // POINT:FRAMES says 500; the data section holds 499 (the header's 1..499)
  EXPECT_EQ(t.marker_count(), 40);
  EXPECT_NEAR(t.fps, 65.0533447, 1e-6);
  EXPECT_EQ(t.labels[0], "Channel101");
  EXPECT_EQ(t.labels[4], "Channel109");
  EXPECT_TRUE(has_warning(t, "POINT:DATA_START is 0")) << warnings_of(t);
  EXPECT_TRUE(has_warning(t, "POINT:FRAMES says 500 frames")) << warnings_of(t);
  // Frame 249, Channel101 (python from block 8: 1759.5223, -442.7007, -117.3223 mm).
  EXPECT_NEAR(t.positions(249, 0), 1.7595223, 1e-6);
  EXPECT_NEAR(t.positions(249, 1), -0.4427007, 1e-6);
  EXPECT_NEAR(t.positions(249, 2), -0.1173223, 1e-6);
}

TEST(ReadC3dConformance, Mocap36ParameterWithoutDescriptionByte) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/mocap36.c3d");
  const Take t = read_file_ok(path);
  EXPECT_EQ(t.frame_count(), 1380);
  EXPECT_EQ(t.marker_count(), 36);
  EXPECT_DOUBLE_EQ(t.fps, 100.0);
  EXPECT_EQ(t.labels[0], "Skeleton_Hip2");
  EXPECT_EQ(t.labels[4], "Skeleton_Chest1");
  EXPECT_EQ(t.labels[35], "Skeleton_RFoot2");
  EXPECT_TRUE(t.warnings.empty()) << warnings_of(t);
  EXPECT_NEAR(t.positions(690, 0), -0.1494506, 1e-6);
  EXPECT_NEAR(t.positions(690, 1), 1.5448630, 1e-6);
  EXPECT_NEAR(t.positions(690, 2), 0.9540317, 1e-6);
  EXPECT_FALSE(t.positions.array().isNaN().any());
  EXPECT_TRUE((t.positions.array() == 0).any());  // its invalid samples hold 0
  EXPECT_GT((t.valid == 0).count(), 0);
}

TEST(ReadC3dConformance, PlugInGaitFilesReadWithModelOutputs) {
  KEYPOSE_REQUIRE_FILE(motion, "conformance/PiG_Motion-FlatFoot-Full.c3d");
  KEYPOSE_REQUIRE_FILE(calibration, "conformance/PiG_Calibration-FlatFoot-Full.c3d");
  const Take m = read_file_ok(motion);
  EXPECT_EQ(m.frame_count(), 315);
  EXPECT_EQ(m.marker_count(), 193);
  EXPECT_DOUBLE_EQ(m.fps, 100.0);
  EXPECT_EQ(m.labels[0], "RFHD");
  EXPECT_EQ(m.subject, "BELT_C");
  EXPECT_NEAR(m.positions(157, 2), 1.4329923, 1e-6);  // RFHD height, frame 157
  const Take c = read_file_ok(calibration);
  EXPECT_EQ(c.frame_count(), 94);
  EXPECT_EQ(c.marker_count(), 137);
  EXPECT_EQ(c.labels[0], "LFHD");
}

TEST(ReadC3dArchive, ChoreonetTakeIs80HzMmZUpWith41PrefixedMarkers) {
  KEYPOSE_REQUIRE_FILE(path, "choreonet/c3d/1.c3d");
  const Take t = read_file_ok(path);
  EXPECT_EQ(t.frame_count(), 4156);
  EXPECT_EQ(t.marker_count(), 41);
  EXPECT_DOUBLE_EQ(t.fps, 80.0);
  EXPECT_EQ(t.source_unit, "mm");
  EXPECT_EQ(t.source_up_axis, 'z');
  EXPECT_EQ(t.subject, "vskvskok2");
  EXPECT_EQ(t.labels[0], "vskvskok2:LFHD");
  EXPECT_EQ(t.labels[40], "vskvskok2:RMT5");
  EXPECT_TRUE((t.valid == 1).all());
  EXPECT_TRUE(t.warnings.empty()) << warnings_of(t);
  // Frame 2078, LFHD (python: 132.4775, 461.7769, 1653.6594 mm).
  EXPECT_NEAR(t.positions(2078, 0), 0.1324775, 1e-6);
  EXPECT_NEAR(t.positions(2078, 1), 0.4617769, 1e-6);
  EXPECT_NEAR(t.positions(2078, 2), 1.6536594, 1e-6);
}

TEST(ReadC3dArchive, ChoreonetTruncatedCopyReadsWhatIsComplete) {
  KEYPOSE_REQUIRE_FILE(path, "choreonet/c3d/1.c3d");
  auto bytes = ::keypose::testing::read_bytes(path);
  const std::size_t data_start = 9 * 512, frame_bytes = 41 * 16;
  bytes.resize(data_start + 3000 * frame_bytes + 100);
  auto r = read_c3d(bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frame_count(), 3000);
  EXPECT_NEAR(r->positions(2078, 2), 1.6536594, 1e-6);
  EXPECT_TRUE(has_warning(*r, "POINT:FRAMES says 4156 frames of 41 markers")) << warnings_of(*r);

  bytes.resize(data_start + 1000 * frame_bytes);  // under a quarter: the counts cannot be trusted
  r = read_c3d(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);

  bytes.resize(data_start);  // header and parameters only
  r = read_c3d(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(r.error().message.find("the data section holds 0 bytes"), std::string::npos) << r.error().message;
}

TEST(ReadC3dArchive, EveryChoreonetFileIs80HzWith41Or40MarkersZUp) {
  KEYPOSE_REQUIRE_FILE(dir_probe, "choreonet/c3d/1.c3d");
  const std::filesystem::path dir = std::filesystem::path(dir_probe).parent_path();
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".c3d") continue;
    ++files;
    const std::string file = entry.path().string();
    const std::string name = entry.path().stem().string();
    const Take t = read_file_ok(file);
    EXPECT_DOUBLE_EQ(t.fps, 80.0) << name;
    EXPECT_EQ(t.marker_count(), name == "22" ? 40 : 41) << name;
    EXPECT_FALSE(t.subject.empty()) << name;
    EXPECT_GT(t.frame_count(), 300) << name;
    // Z up in metres: the head (LFHD) is far above the ankle (LANK) in the first frame.
    int lfhd = -1, lank = -1;
    for (int m = 0; m < t.marker_count(); ++m) {
      const std::string& l = t.labels[m];
      if (l.size() >= 4 && l.compare(l.size() - 4, 4, "LFHD") == 0) lfhd = m;
      if (l.size() >= 4 && l.compare(l.size() - 4, 4, "LANK") == 0) lank = m;
    }
    ASSERT_GE(lfhd, 0) << name;
    ASSERT_GE(lank, 0) << name;
    EXPECT_GT(t.positions(0, 3 * lfhd + 2), 1.2) << name;
    EXPECT_LT(t.positions(0, 3 * lank + 2), 0.3) << name;
  }
  EXPECT_GE(files, 20);
}

TEST(ReadC3dArchive, Hdm05AndCmuAre120HzWithSubjects) {
  KEYPOSE_REQUIRE_FILE(bd, "hdm05-cmu/HDM_bd_05-01_01_120.c3d");
  KEYPOSE_REQUIRE_FILE(mm, "hdm05-cmu/HDM_mm_01-02_03_120.c3d");
  KEYPOSE_REQUIRE_FILE(cmu, "hdm05-cmu/85_02.c3d");
  const Take b = read_file_ok(bd);
  EXPECT_EQ(b.frame_count(), 5920);
  EXPECT_EQ(b.marker_count(), 44);
  EXPECT_DOUBLE_EQ(b.fps, 120.0);
  EXPECT_EQ(b.labels[0], "*0");
  EXPECT_EQ(b.labels[3], "Bastian:LFHD");
  EXPECT_EQ(b.subject, "Bastian");
  // Frame 2960, Bastian:LFHD (python: 75.0303, -31.3934, 1749.2410 mm).
  EXPECT_NEAR(b.positions(2960, 9), 0.0750303, 1e-6);
  EXPECT_NEAR(b.positions(2960, 10), -0.0313934, 1e-6);
  EXPECT_NEAR(b.positions(2960, 11), 1.7492410, 1e-6);
  const Take m = read_file_ok(mm);
  EXPECT_EQ(m.frame_count(), 3990);
  EXPECT_EQ(m.subject, "meinard");
  const Take c = read_file_ok(cmu);
  EXPECT_EQ(c.frame_count(), 810);
  EXPECT_EQ(c.marker_count(), 41);
  EXPECT_DOUBLE_EQ(c.fps, 120.0);
  EXPECT_EQ(c.labels[0], "Male:LFWT");
  EXPECT_EQ(c.subject, "Male");
  EXPECT_NEAR(c.positions(405, 0), -0.5123996, 1e-6);
  EXPECT_NEAR(c.positions(405, 2), 0.9523637, 1e-6);
}

}  // namespace
}  // namespace keypose
