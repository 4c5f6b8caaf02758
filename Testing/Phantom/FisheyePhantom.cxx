#include "FisheyePhantom.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace FisheyePhantom
{
namespace
{
// splitmix64: a counter-based generator, so every voxel's noise depends only on (seed, index).
std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double Uniform(std::uint64_t key)
{
  return (Mix(key) >> 11) * (1.0 / 9007199254740992.0); // [0, 1)
}

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed)
  {
  }
  double Next() { return Uniform(this->State++); }
  double Range(double lo, double hi) { return lo + (hi - lo) * this->Next(); }

private:
  std::uint64_t State;
};

constexpr double Pi = 3.14159265358979323846;

// Standard normal from two uniforms of the voxel's own stream (Box-Muller).
double Gaussian(std::uint64_t seed, std::uint64_t index)
{
  const double u1 = std::max(Uniform(seed ^ (2 * index)), 1e-300);
  const double u2 = Uniform(seed ^ (2 * index + 1) ^ 0x5851f42d4c957f2dULL);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * Pi * u2);
}
} // namespace

//------------------------------------------------------------------------------
Volume Generate(const Parameters& p)
{
  Volume vol;
  std::copy(p.Size, p.Size + 3, vol.Size);
  vol.Spacing = p.Spacing;
  const int nx = std::max(1, p.Size[0]);
  const int ny = std::max(1, p.Size[1]);
  const int nz = std::max(1, p.Size[2]);
  const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
  std::vector<float> v(n);

  // Matrix with faint ply banding along y.
  const double plyPeriod = std::max(4.0, ny / 5.0);
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      const float base =
        static_cast<float>(MatrixValue + 700.0 * std::sin(2.0 * Pi * y / plyPeriod));
      float* row = v.data() + (static_cast<std::size_t>(z) * ny + y) * nx;
      std::fill(row, row + nx, base);
    }
  }

  Random rng(p.Seed);
  // A few fibres along x and along z (alternating), radius 2-4 voxels.
  const int fibres = std::max(2, std::min(12, (nx + nz) / 150));
  for (int f = 0; f < fibres; ++f)
  {
    const bool alongX = (f % 2) == 0;
    const double radius = rng.Range(2.0, 4.0);
    const double cy = rng.Range(0.15, 0.85) * (ny - 1);
    const double cw = rng.Range(0.05, 0.95) * ((alongX ? nz : nx) - 1);
    const int y0 = std::max(0, static_cast<int>(std::floor(cy - radius - 1)));
    const int y1 = std::min(ny - 1, static_cast<int>(std::ceil(cy + radius + 1)));
    const int wn = alongX ? nz : nx;
    const int w0 = std::max(0, static_cast<int>(std::floor(cw - radius - 1)));
    const int w1 = std::min(wn - 1, static_cast<int>(std::ceil(cw + radius + 1)));
    for (int y = y0; y <= y1; ++y)
    {
      for (int w = w0; w <= w1; ++w)
      {
        const double d = std::hypot(y - cy, w - cw);
        if (d > radius + 0.5)
        {
          continue;
        }
        const float value = d <= radius - 0.5
          ? static_cast<float>(FibreValue)
          : static_cast<float>(FibreValue + (MatrixValue - FibreValue) * (d - radius + 0.5));
        const int len = alongX ? nx : nz;
        for (int t = 0; t < len; ++t)
        {
          const int x = alongX ? t : w;
          const int z = alongX ? w : t;
          v[(static_cast<std::size_t>(z) * ny + y) * nx + x] = value;
        }
      }
    }
  }

  // Pores: the showcase pore first (middle XZ slice), then random ones away from it.
  Pore showcase;
  showcase.Center[0] = std::floor(0.58 * (nx - 1));
  showcase.Center[1] = std::floor(0.5 * (ny - 1));
  showcase.Center[2] = std::floor(0.46 * (nz - 1));
  showcase.SemiAxes[0] = std::min(5.0, std::max(1.0, 0.02 * nx));
  showcase.SemiAxes[1] = std::min(3.0, std::max(1.0, 0.1 * ny));
  showcase.SemiAxes[2] = std::min(4.0, std::max(1.0, 0.016 * nz));
  vol.Pores.push_back(showcase);
  const double keepAway = 6.0 * showcase.SemiAxes[0] + 12.0;
  const std::size_t pores = std::max<std::size_t>(4, n / 40000);
  for (std::size_t i = 0; i < pores; ++i)
  {
    Pore pore;
    for (int a = 0; a < 3; ++a)
    {
      pore.SemiAxes[a] = rng.Range(1.0, 6.0);
    }
    pore.Center[0] = rng.Range(0.0, nx - 1.0);
    pore.Center[1] = rng.Range(0.0, ny - 1.0);
    pore.Center[2] = rng.Range(0.0, nz - 1.0);
    if (std::hypot(pore.Center[0] - showcase.Center[0], pore.Center[2] - showcase.Center[2]) <
      keepAway)
    {
      continue;
    }
    vol.Pores.push_back(pore);
  }
  for (const Pore& pore : vol.Pores)
  {
    int lo[3], hi[3];
    const int size[3] = { nx, ny, nz };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max(0, static_cast<int>(std::floor(pore.Center[a] - pore.SemiAxes[a])));
      hi[a] = std::min(size[a] - 1, static_cast<int>(std::ceil(pore.Center[a] + pore.SemiAxes[a])));
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
    {
      for (int y = lo[1]; y <= hi[1]; ++y)
      {
        for (int x = lo[0]; x <= hi[0]; ++x)
        {
          const double dx = (x - pore.Center[0]) / pore.SemiAxes[0];
          const double dy = (y - pore.Center[1]) / pore.SemiAxes[1];
          const double dz = (z - pore.Center[2]) / pore.SemiAxes[2];
          if (dx * dx + dy * dy + dz * dz <= 1.0)
          {
            v[(static_cast<std::size_t>(z) * ny + y) * nx + x] = PoreValue;
          }
        }
      }
    }
  }

  // Noise and quantisation.
  vol.Voxels.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double value = v[i] + 600.0 * Gaussian(p.Seed * 0x2545f4914f6cdd1dULL, i);
    vol.Voxels[i] = static_cast<std::uint16_t>(std::min(65535.0, std::max(0.0, std::round(value))));
  }
  return vol;
}

//------------------------------------------------------------------------------
bool WriteMetaImage(const Volume& vol, const std::string& mhdPath, std::string& error)
{
  const std::string::size_type dot = mhdPath.rfind(".mhd");
  if (dot == std::string::npos || dot + 4 != mhdPath.size())
  {
    error = "output file name must end in .mhd: " + mhdPath;
    return false;
  }
  const std::string stem = mhdPath.substr(0, dot);
  const std::string rawPath = stem + ".raw";
  const std::string::size_type slash = rawPath.find_last_of('/');
  const std::string rawName = slash == std::string::npos ? rawPath : rawPath.substr(slash + 1);

  std::ofstream raw(rawPath, std::ios::binary);
  for (std::uint16_t value : vol.Voxels)
  {
    const unsigned char bytes[2] = { static_cast<unsigned char>(value & 0xff),
      static_cast<unsigned char>(value >> 8) };
    raw.write(reinterpret_cast<const char*>(bytes), 2);
  }
  if (!raw)
  {
    error = "cannot write " + rawPath;
    return false;
  }
  raw.close();

  std::ofstream mhd(mhdPath);
  mhd << "ObjectType = Image\n"
      << "NDims = 3\n"
      << "BinaryData = True\n"
      << "BinaryDataByteOrderMSB = False\n"
      << "CompressedData = False\n"
      << "Offset = 0 0 0\n"
      << "ElementSpacing = " << vol.Spacing << " " << vol.Spacing << " " << vol.Spacing << "\n"
      << "DimSize = " << vol.Size[0] << " " << vol.Size[1] << " " << vol.Size[2] << "\n"
      << "ElementType = MET_USHORT\n"
      << "ElementDataFile = " << rawName << "\n";
  if (!mhd)
  {
    error = "cannot write " + mhdPath;
    return false;
  }

  std::ofstream csv(stem + ".pores.csv");
  csv << "cx,cy,cz,ax,ay,az\n";
  for (const Pore& pore : vol.Pores)
  {
    char line[256];
    std::snprintf(line, sizeof(line), "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", pore.Center[0],
      pore.Center[1], pore.Center[2], pore.SemiAxes[0], pore.SemiAxes[1], pore.SemiAxes[2]);
    csv << line;
  }
  if (!csv)
  {
    error = "cannot write " + stem + ".pores.csv";
    return false;
  }
  return true;
}
}
