#include "Shading.h"

#include "Scalars.h"
#include "WorkerPool.h"

#include <algorithm>
#include <cmath>

namespace slicecast
{

std::uint16_t NormalCode::Encode(const glm::dvec3& d)
{
  const double sum = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  if (!(sum > 0.0) || !(sum < HUGE_VAL))
  {
    return Zero;
  }
  double x = d.x / sum, y = d.y / sum;
  if (d.z < 0.0)
  {
    const double fx = (1.0 - std::abs(y)) * (x < 0.0 ? -1.0 : 1.0);
    const double fy = (1.0 - std::abs(x)) * (y < 0.0 ? -1.0 : 1.0);
    x = fx, y = fy;
  }
  // x, y in [-1, 1]: to [0, 255], rounded to nearest (the values are not negative).
  const int u = std::min(255, static_cast<int>((x * 0.5 + 0.5) * 255.0 + 0.5));
  const int v = std::min(255, static_cast<int>((y * 0.5 + 0.5) * 255.0 + 0.5));
  const int code = (v << 8) | u;
  return code == Zero ? 0xFFFF : static_cast<std::uint16_t>(code); // both corners are -z
}

glm::vec3 NormalCode::Decode(std::uint16_t code)
{
  if (code == Zero)
  {
    return glm::vec3(0.0f);
  }
  double x = (code & 0xFF) / 255.0 * 2.0 - 1.0, y = (code >> 8) / 255.0 * 2.0 - 1.0;
  const double z = 1.0 - std::abs(x) - std::abs(y);
  if (z < 0.0)
  {
    const double fx = (1.0 - std::abs(y)) * (x < 0.0 ? -1.0 : 1.0);
    const double fy = (1.0 - std::abs(x)) * (y < 0.0 ? -1.0 : 1.0);
    x = fx, y = fy;
  }
  return glm::vec3(glm::normalize(glm::dvec3(x, y, z)));
}

namespace
{

// Central differences in index units, one-sided where a neighbour is missing; the
// derivative along an axis of one voxel is 0. Row by row, the x neighbours from the row and
// the y and z ones from the rows around it.
template <class T>
void GradientsOfSlab(const Volume& volume, const glm::dmat3& indexToDataGradient,
  double magnitudeScale, int z0, int z1, GradientField& field)
{
  // Elements of the scalars (one component of interleaved tuples) and voxels of the field.
  const T* data = volume.First<T>();
  const std::array<int, 3>& d = volume.Dimensions;
  const std::ptrdiff_t sx = volume.Stride(0), sy = volume.Stride(1), sz = volume.Stride(2);
  const std::ptrdiff_t vy = d[0], vz = std::ptrdiff_t(d[0]) * d[1];
  for (int z = z0; z < z1; ++z)
  {
    const int zlo = std::max(z - 1, 0), zhi = std::min(z + 1, d[2] - 1);
    const double wz = zhi > zlo ? 1.0 / (zhi - zlo) : 0.0;
    for (int y = 0; y < d[1]; ++y)
    {
      const int ylo = std::max(y - 1, 0), yhi = std::min(y + 1, d[1] - 1);
      const double wy = yhi > ylo ? 1.0 / (yhi - ylo) : 0.0;
      const std::ptrdiff_t row = y * vy + z * vz;
      const T* at = data + y * sy + z * sz;
      const T* below = data + ylo * sy + z * sz;
      const T* above = data + yhi * sy + z * sz;
      const T* before = data + y * sy + zlo * sz;
      const T* after = data + y * sy + zhi * sz;
      for (int x = 0; x < d[0]; ++x)
      {
        const int xlo = std::max(x - 1, 0), xhi = std::min(x + 1, d[0] - 1);
        const double wx = xhi > xlo ? 1.0 / (xhi - xlo) : 0.0;
        const glm::dvec3 g(
          (static_cast<double>(at[xhi * sx]) - static_cast<double>(at[xlo * sx])) * wx,
          (static_cast<double>(above[x * sx]) - static_cast<double>(below[x * sx])) * wy,
          (static_cast<double>(after[x * sx]) - static_cast<double>(before[x * sx])) * wz);
        const glm::dvec3 inData = indexToDataGradient * g;
        const double magnitude = std::sqrt(glm::dot(inData, inData));
        const std::ptrdiff_t i = row + x;
        if (!(magnitude < HUGE_VAL)) // NaN (a NaN neighbour) or infinite
        {
          field.Normals[i] = NormalCode::Zero;
          field.Magnitudes[i] = 0;
          continue;
        }
        field.Normals[i] = NormalCode::Encode(inData);
        field.Magnitudes[i] =
          static_cast<std::uint8_t>(std::min(255.0, magnitude * magnitudeScale) + 0.5);
      }
    }
  }
}

} // namespace

void GradientField::Build(const Volume& volume, int threads)
{
  const std::size_t n = volume.VoxelCount();
  this->Normals.assign(n, NormalCode::Zero);
  this->Magnitudes.assign(n, 0);
  if (!volume.Scalars || n == 0)
  {
    return;
  }
  const std::array<double, 2> range = ScalarRange(volume);
  // f(x) = f(J^-1 (x - o)) for the linear part J of IndexToData, so the data-space
  // gradient is J^-T times the index-space one; the normal is its opposite.
  const glm::dmat3 J(volume.IndexToData);
  const glm::dmat3 toData = -glm::transpose(glm::inverse(J));
  const double meanSpacing = (glm::length(J[0]) + glm::length(J[1]) + glm::length(J[2])) / 3.0;
  this->MaximumMagnitude = 0.25 * (range[1] - range[0]);
  this->MagnitudeScale = range[1] > range[0] ? 255.0 / this->MaximumMagnitude * meanSpacing : 1.0;
  threads = ResolveThreadCount(threads);
  const int slabs = std::max(1, std::min(threads, volume.Dimensions[2]));
  WorkerPool pool;
  pool.SetThreadCount(slabs);
  const int depth = volume.Dimensions[2];
  pool.Run(slabs, [&](int slab, int) {
    const int z0 = static_cast<int>(std::int64_t(depth) * slab / slabs);
    const int z1 = static_cast<int>(std::int64_t(depth) * (slab + 1) / slabs);
    DispatchScalarType(volume.Type, [&](auto tag) {
      GradientsOfSlab<decltype(tag)>(volume, toData, this->MagnitudeScale, z0, z1, *this);
    });
  });
}

void ShadingTable::Build(const Lighting& lighting, const glm::dmat4& dataToWorld)
{
  // Gray lights: every colour of every light has equal channels.
  auto gray = [](const glm::dvec3& c) { return c.r == c.g && c.g == c.b; };
  this->Monochrome = true;
  for (const DirectionalLight& light : lighting.Lights)
    this->Monochrome =
      this->Monochrome && gray(light.Ambient) && gray(light.Diffuse) && gray(light.Specular);
  this->Entries.resize(this->Monochrome ? 0 : NormalCode::Count);
  this->Gray.resize(this->Monochrome ? NormalCode::Count : 0);
  const glm::dmat3 normalToWorld = glm::transpose(glm::inverse(glm::dmat3(dataToWorld)));
  struct Lit
  {
    glm::dvec3 L, H, Ambient, Diffuse, Specular;
  };
  std::vector<Lit> lights;
  const glm::dvec3 toEye = glm::normalize(lighting.ToEye);
  glm::dvec3 ambient(0.0);
  for (const DirectionalLight& light : lighting.Lights)
  {
    ambient += lighting.Ambient * light.Ambient;
    const double length = glm::length(light.Direction);
    if (!(length > 0.0))
      continue;
    const glm::dvec3 L = light.Direction / length;
    const glm::dvec3 h = L + toEye;
    const double hl = glm::length(h);
    lights.push_back(
      { L, hl > 0.0 ? h / hl : glm::dvec3(0.0), light.Ambient, light.Diffuse, light.Specular });
  }
  for (int code = 0; code < NormalCode::Count; ++code)
  {
    glm::dvec3 diffuse = ambient, specular(0.0);
    if (code != NormalCode::Zero)
    {
      glm::dvec3 n = glm::normalize(
        normalToWorld * glm::dvec3(NormalCode::Decode(static_cast<std::uint16_t>(code))));
      if (lighting.TwoSided && glm::dot(n, toEye) < 0.0)
        n = -n;
      for (const Lit& light : lights)
      {
        const double nl = glm::dot(n, light.L), nh = glm::dot(n, light.H);
        if (nl > 0.0)
        {
          diffuse += lighting.Diffuse * nl * light.Diffuse;
          if (nh > 0.001)
            specular += lighting.Specular * std::pow(nh, lighting.SpecularPower) * light.Specular;
        }
      }
    }
    if (this->Monochrome)
    {
      auto fixed = [](double v) {
        return static_cast<std::uint16_t>(std::clamp(v * GrayScale + 0.5, 0.0, 65535.0));
      };
      this->Gray[code] = { fixed(diffuse.r), fixed(specular.r) };
    }
    else
      this->Entries[code] = { glm::vec3(diffuse), glm::vec3(specular) };
  }
}

} // namespace slicecast
