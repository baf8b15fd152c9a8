#include <cmath>

#include "core/io/c3d_sections.h"
#include "core/io/rotation_to_z_up.h"

namespace keypose::c3d {

void read_points(const Parameters& params, const PointLayout& layout, std::uint64_t frame_bytes,
                 std::size_t frames, const PointSpace& space, Take& take) {
  const Decoder& dec = params.dec;
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(space.up, space.up_negative);
  const Eigen::Index nf = static_cast<Eigen::Index>(frames);
  const Eigen::Index nm = static_cast<Eigen::Index>(layout.used);
  take.positions = MatrixRXf::Zero(nf, 3 * nm);
  take.valid = ValidityRX::Zero(nf, nm);
  std::size_t non_finite = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const std::size_t base = layout.data_start + static_cast<std::size_t>(f) * frame_bytes;
    for (Eigen::Index m = 0; m < nm; ++m) {
      const std::size_t o = base + static_cast<std::size_t>(m) * 4 * layout.word_bytes;
      Eigen::Vector3d p;
      bool ok;
      if (layout.is_float) {
        p << dec.f32(o), dec.f32(o + 4), dec.f32(o + 8);
        const double residual = dec.f32(o + 12);
        ok = std::isfinite(residual) && residual > -0.5;  // the residual word, as a float, is -1 when invalid
      } else {
        p = Eigen::Vector3d(dec.i16(o), dec.i16(o + 2), dec.i16(o + 4)) * layout.scale;
        ok = dec.i16(o + 6) >= 0;  // the high byte is the camera mask; its sign bit marks an invalid sample
      }
      if (ok && !p.allFinite()) {
        ok = false;
        ++non_finite;
      }
      if (!ok) continue;
      take.positions.block<1, 3>(f, 3 * m) = (to_z_up * p * space.metres).transpose().cast<float>();
      take.valid(f, m) = 1;
    }
  }
  if (non_finite > 0)
    take.warnings.push_back("C3D: " + std::to_string(non_finite) +
                            " samples held non-finite coordinates; marked invalid");
}

}  // namespace keypose::c3d
