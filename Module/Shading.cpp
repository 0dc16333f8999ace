#include "Shading.h"

#include "Scalars.h"
#include "WorkerPool.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace slicecast
{

std::uint16_t NormalCode::Encode(const glm::dvec3& d)
{
  const double sum = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  if (!(sum > 0.0) || !std::isfinite(sum))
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
  const int u = static_cast<int>(std::lround((x * 0.5 + 0.5) * 255.0));
  const int v = static_cast<int>(std::lround((y * 0.5 + 0.5) * 255.0));
  const int code = (std::clamp(v, 0, 255) << 8) | std::clamp(u, 0, 255);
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
// derivative along an axis of one voxel is 0.
template <class T>
void GradientsOfSlab(const Volume& volume, const glm::dmat3& indexToDataGradient, double magnitudeScale, int z0,
  int z1, GradientField& field)
{
  const T* data = static_cast<const T*>(volume.Scalars);
  const std::array<int, 3>& d = volume.Dimensions;
  const std::ptrdiff_t stride[3] = { volume.Stride(0), volume.Stride(1), volume.Stride(2) };
  for (int z = z0; z < z1; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
      {
        const int at[3] = { x, y, z };
        const std::ptrdiff_t i = x + y * stride[1] + z * stride[2];
        glm::dvec3 g;
        for (int a = 0; a < 3; ++a)
        {
          const int lo = std::max(at[a] - 1, 0), hi = std::min(at[a] + 1, d[a] - 1);
          const double vlo = static_cast<double>(data[i + (lo - at[a]) * stride[a]]);
          const double vhi = static_cast<double>(data[i + (hi - at[a]) * stride[a]]);
          g[a] = hi > lo ? (vhi - vlo) / (hi - lo) : 0.0;
        }
        const glm::dvec3 inData = indexToDataGradient * g;
        const double magnitude = glm::length(inData);
        if (!std::isfinite(magnitude))
        {
          field.Normals[i] = NormalCode::Zero;
          field.Magnitudes[i] = 0;
          continue;
        }
        field.Normals[i] = NormalCode::Encode(inData);
        field.Magnitudes[i] = static_cast<std::uint8_t>(std::min(255.0, magnitude * magnitudeScale) + 0.5);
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
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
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
  this->Diffuse.resize(NormalCode::Count);
  this->Specular.resize(NormalCode::Count);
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
    lights.push_back({ L, hl > 0.0 ? h / hl : glm::dvec3(0.0), light.Ambient, light.Diffuse, light.Specular });
  }
  for (int code = 0; code < NormalCode::Count; ++code)
  {
    glm::dvec3 diffuse = ambient, specular(0.0);
    if (code != NormalCode::Zero)
    {
      glm::dvec3 n = glm::normalize(normalToWorld * glm::dvec3(NormalCode::Decode(static_cast<std::uint16_t>(code))));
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
    this->Diffuse[code] = glm::vec3(diffuse);
    this->Specular[code] = glm::vec3(specular);
  }
}

} // namespace slicecast
