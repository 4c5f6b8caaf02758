/**
 * @file    FisheyePhantom.h
 * @brief   Deterministic CT-like phantom in the spirit of the thesis' pores dataset.
 *
 * A CFRP-like matrix (with faint ply banding along y and Gaussian noise), a few bright fibres
 * running along x and z, and small dark ellipsoidal pores with semi-axes of 1 to 6 voxels.
 * One "showcase" pore sits on the middle XZ slice, away from the other pores, where the sample
 * view and the tests put the lens. The same parameters always give the same voxels.
 */

#ifndef FisheyePhantom_h
#define FisheyePhantom_h

#include <cstdint>
#include <string>
#include <vector>

namespace FisheyePhantom
{
struct Parameters
{
  int Size[3] = { 800, 75, 800 };
  double Spacing = 10.5;
  std::uint64_t Seed = 2017;
};

/** A pore: centre and semi-axes in voxel (index) units. */
struct Pore
{
  double Center[3];
  double SemiAxes[3];
};

struct Volume
{
  int Size[3] = { 0, 0, 0 };
  double Spacing = 1.0;
  std::vector<std::uint16_t> Voxels; // x fastest, then y, then z
  std::vector<Pore> Pores;           // Pores[0] is the showcase pore
};

/** Intensities of the phantom's materials (before noise). */
constexpr std::uint16_t PoreValue = 4000;
constexpr std::uint16_t MatrixValue = 18000;
constexpr std::uint16_t FibreValue = 27000;
/** A threshold that separates pores from everything else despite the noise. */
constexpr std::uint16_t PoreThreshold = 11000;

Volume Generate(const Parameters& parameters);

/**
 * Write MetaImage (name.mhd + name.raw, little-endian MET_USHORT) and name.pores.csv (one pore
 * a line: cx, cy, cz, ax, ay, az in voxels). Returns false with a message on failure.
 */
bool WriteMetaImage(const Volume& volume, const std::string& mhdPath, std::string& error);
}

#endif
