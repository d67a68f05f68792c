// Occlusion speed (Google Benchmark) — our pass against raw Embree rtcOccluded16 on the same rays —
// and, with --accuracy, the sunlit-fraction error table of docs/accuracy.md.
//
//   build/release/tests/bench/bench_occlusion                # speed
//   build/release/tests/bench/bench_occlusion --accuracy     # error vs a 4096-sample reference
//   build/release/tests/bench/bench_occlusion --side-by-side # the pass / raw Embree ratio of docs/performance.md
#include "tests/bench/bench_main.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <array>
#include <map>
#include <memory>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/occlusion.h"
#include "core/parallel.h"
#include "core/scene.h"

namespace {

using namespace vitrail;

const Scene& scene_named(const std::string& name) {
  static std::map<std::string, Scene> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, load_scene(data_dir() / "scenes" / (name + ".toml"))).first;
  return it->second;
}

// An afternoon sun that lights most south- and west-facing panes.
const Enu kSun = enu_from_az_el(225.0, 35.0);

Fidelity with_samples(const Scene& s, int shadow, int sun) {
  Fidelity f = s.fidelity;
  f.shadow_samples = shadow;
  f.sun_samples = sun;
  f.sky = SkyModel::off;
  return f;
}

void BM_OcclusionPass(benchmark::State& state) {
  const Scene& s = scene_named("st-vitus");
  const Occlusion occ(s, with_samples(s, static_cast<int>(state.range(0)), 4));
  std::uint64_t rays = 0;
  for (auto _ : state) {
    const auto v = occ.evaluate(kSun, nullptr);
    for (const auto& p : v) rays += p.rays;
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
  state.counters["panes"] = static_cast<double>(s.panes.size());
}
BENCHMARK(BM_OcclusionPass)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same rays through rtcOccluded16 alone: a BVH built with the pass's flags (one-thread device,
// RTC_SCENE_FLAG_ROBUST, RTC_BUILD_QUALITY_HIGH), every packet of the frame generated once and kept,
// and per frame only tfar reset before each call (rtcOccluded16 writes nothing else). The packets are
// grouped by pane and spread over panes with the same parallel_for as the pass.
class RawEmbree {
 public:
  RawEmbree(const Scene& s, const Fidelity& f) {
    const Occlusion occ(s, f);
    const glm::dvec3 sun{kSun.east, kSun.north, kSun.up};
    const auto disk = sun_disk_directions(sun, f.sun_samples);
    for (std::size_t i = 0; i < s.panes.size(); ++i) {
      Pane& pane = panes_.emplace_back();
      // The pass's work, in its order: every pane's ground points toward the sun (the ground light's
      // sunlit share), then, for a pane facing the sun, per sun-disk direction packets of 16 points.
      const auto ground = occ.ground_origins(i);
      for (std::size_t base = 0; base < ground.size(); base += 16) {
        pane.push_back(packet(sun, base, ground.size(), [&](std::size_t k) { return glm::dvec3(ground[k]); }));
        pane.back().ground = true;
      }
      const glm::dvec3 n = s.windows[static_cast<std::size_t>(s.panes[i].window)].frame.n;
      if (glm::dot(n, sun) <= 0) continue;
      const auto& pts = occ.sample_points(i);
      for (const glm::dvec3& d : disk)
        for (std::size_t base = 0; base < pts.size(); base += 16)
          pane.push_back(packet(d, base, pts.size(), [&](std::size_t k) { return pts[k] + kRayOffset * n; }));
    }
    for (const Pane& pane : panes_)
      for (const Packet& p : pane) count(p);
    device_ = rtcNewDevice("threads=1");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, s.building->vertices.size()));
    for (std::size_t i = 0; i < s.building->vertices.size(); ++i)
      v[3 * i] = s.building->vertices[i].x, v[3 * i + 1] = s.building->vertices[i].y, v[3 * i + 2] = s.building->vertices[i].z;
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, s.building->triangle_count()));
    std::copy(s.building->triangles.begin(), s.building->triangles.end(), t);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }
  ~RawEmbree() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  RawEmbree(const RawEmbree&) = delete;
  RawEmbree& operator=(const RawEmbree&) = delete;

  struct Blocked {
    std::uint64_t sun = 0, ground = 0;
  };
  // One frame: every packet traced; the blocked rays of the sun disk and of the ground points.
  Blocked frame() {
    std::vector<Blocked> blocked(panes_.size());
    parallel_for(panes_.size(), [&](std::size_t i) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      for (Packet& p : panes_[i]) {
        for (int k = 0; k < 16; ++k) p.ray.tfar[k] = INFINITY;
        rtcOccluded16(p.valid, scene_, &ctx, &p.ray);
        std::uint64_t& b = p.ground ? blocked[i].ground : blocked[i].sun;
        for (int k = 0; k < 16; ++k) b += p.valid[k] && p.ray.tfar[k] < 0.f;
      }
    });
    Blocked sum;
    for (const Blocked& b : blocked) sum.sun += b.sun, sum.ground += b.ground;
    return sum;
  }
  std::uint64_t sun_rays() const { return sun_rays_; }
  std::uint64_t ground_rays() const { return ground_rays_; }

 private:
  struct Packet {
    alignas(64) RTCRay16 ray;
    alignas(64) int valid[16];
    bool ground = false;
  };
  using Pane = std::vector<Packet>;
  // A packet of direction d over points [base, min(base + 16, count)) given by point(k).
  template <class Point>
  Packet packet(glm::dvec3 d, std::size_t base, std::size_t count, Point point) {
    Packet p;
    for (std::size_t k = 0; k < 16; ++k) {
      const bool on = base + k < count;
      const glm::dvec3 o = on ? point(base + k) : glm::dvec3(0);
      p.ray.org_x[k] = float(o.x), p.ray.org_y[k] = float(o.y), p.ray.org_z[k] = float(o.z);
      p.ray.dir_x[k] = float(d.x), p.ray.dir_y[k] = float(d.y), p.ray.dir_z[k] = float(d.z);
      p.ray.tnear[k] = 0, p.ray.time[k] = 0, p.ray.mask[k] = ~0u, p.ray.id[k] = unsigned(k), p.ray.flags[k] = 0;
      p.valid[k] = on ? -1 : 0;
    }
    return p;
  }
  void count(const Packet& p) {
    for (int k = 0; k < 16; ++k) (p.ground ? ground_rays_ : sun_rays_) += p.valid[k] ? 1 : 0;
  }
  std::vector<Pane> panes_;
  std::uint64_t sun_rays_ = 0, ground_rays_ = 0;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

void BM_RawEmbree(benchmark::State& state) {
  const Scene& s = scene_named("st-vitus");
  RawEmbree raw(s, with_samples(s, static_cast<int>(state.range(0)), 4));
  std::uint64_t rays = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(raw.frame());
    rays += raw.sun_rays() + raw.ground_rays();
  }
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawEmbree)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// `--side-by-side`: the pass against the raw loop in one process, with process CPU time per frame,
// the median of 9 interleaved repetitions of 200 frames each (pass, raw, pass, raw, ...). The pass and
// the raw loop must agree on the number of blocked rays, or the comparison is void.
int side_by_side() {
  const Scene& s = scene_named("st-vitus");
  std::printf("St. Vitus, %zu panes, sun azimuth 225, elevation 35, 4 sun-disk samples; process CPU time per frame,\n"
              "median of 9 interleaved repetitions x 200 frames\n\n", s.panes.size());
  std::printf("| pane samples | rays per frame (sun disk + ground) | our pass | raw rtcOccluded16 | ratio (raw / ours) |\n|---|---|---|---|---|\n");
  for (int samples : {16, 64, 256}) {
    const Fidelity f = with_samples(s, samples, 4);
    const Occlusion occ(s, f);
    RawEmbree raw(s, f);
    // The pass and the raw loop trace the same rays: the same sun-disk rays with the same blocked
    // count, and the same ground points.
    std::uint64_t ours_blocked = 0, ours_rays = 0;
    const auto vis = occ.evaluate(kSun, nullptr);
    for (const auto& v : vis) {
      ours_rays += v.rays;
      ours_blocked += static_cast<std::uint64_t>(std::llround((1.0 - v.sunlit_fraction) * static_cast<double>(v.rays)));
    }
    const RawEmbree::Blocked raw_blocked = raw.frame();
    std::uint64_t ground_points = 0;
    for (std::size_t i = 0; i < s.panes.size(); ++i) ground_points += occ.ground_origins(i).size();
    if (ours_rays != raw.sun_rays() || ours_blocked != raw_blocked.sun || ground_points != raw.ground_rays()) {
      std::printf("the pass (%llu rays, %llu blocked) and the raw loop (%llu rays, %llu blocked) disagree\n",
                  static_cast<unsigned long long>(ours_rays), static_cast<unsigned long long>(ours_blocked),
                  static_cast<unsigned long long>(raw.sun_rays()), static_cast<unsigned long long>(raw_blocked.sun));
      return 1;
    }
    constexpr int kFrames = 200, kRepetitions = 9;
    std::vector<double> ours, theirs;
    for (int r = 0; r < kRepetitions; ++r) {
      double t0 = process_cpu_seconds();
      for (int k = 0; k < kFrames; ++k) benchmark::DoNotOptimize(occ.evaluate(kSun, nullptr).data());
      ours.push_back((process_cpu_seconds() - t0) / kFrames);
      t0 = process_cpu_seconds();
      for (int k = 0; k < kFrames; ++k) benchmark::DoNotOptimize(raw.frame());
      theirs.push_back((process_cpu_seconds() - t0) / kFrames);
    }
    const double a = median(ours), b = median(theirs);
    std::printf("| %d | %llu + %llu | %.3f ms | %.3f ms | %.2f |\n", samples, static_cast<unsigned long long>(raw.sun_rays()),
                static_cast<unsigned long long>(raw.ground_rays()), 1e3 * a,
                1e3 * b, b / a);
  }
  return 0;
}

// Frame cost against the number of panes: the three bundled scenes at the balanced samples.
void BM_OcclusionScenes(benchmark::State& state) {
  static const char* names[] = {"st-vitus", "chartres", "sainte-chapelle"};
  const Scene& s = scene_named(names[state.range(0)]);
  const Occlusion occ(s, with_samples(s, 64, 4));
  for (auto _ : state) benchmark::DoNotOptimize(occ.evaluate(kSun, nullptr).data());
  state.SetLabel(names[state.range(0)]);
  state.counters["panes"] = static_cast<double>(s.panes.size());
}
BENCHMARK(BM_OcclusionScenes)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Worst absolute sunlit-fraction error against 4096 pane samples × 16 sun-disk samples, over the
// bundled scenes at the sun positions of two days (solstices, every 30 min with the sun up).
int accuracy_table() {
  const char* names[] = {"st-vitus", "chartres", "sainte-chapelle"};
  struct Config { int shadow, sun; double worst = 0, sum = 0, ms = 0; int n = 0; };
  std::vector<Config> configs;
  for (int shadow : {1, 4, 16, 64})
    for (int sun : {1, 4, 16}) configs.push_back({shadow, sun});
  int frames = 0;
  for (const char* name : names) {
    const Scene& s = scene_named(name);
    const Occlusion reference(s, with_samples(s, 4096, 16));
    std::vector<std::unique_ptr<Occlusion>> occ;
    for (const Config& c : configs) occ.push_back(std::make_unique<Occlusion>(s, with_samples(s, c.shadow, c.sun)));
    const SolarCalculator calc(s.site.observer);
    const Zone zone = Zone::parse(s.site.zone);
    for (CivilDate d : {CivilDate{2026, 6, 21}, CivilDate{2026, 12, 21}}) {
      const Interval day = local_day(d, zone);
      for (Instant t = day.begin; t < day.end; t += std::chrono::minutes{30}) {
        const SolarPosition p = calc.position(t);
        if (p.elevation_deg <= 0) continue;
        ++frames;
        const auto ref = reference.evaluate(p, nullptr);
        for (std::size_t c = 0; c < configs.size(); ++c) {
          const auto t0 = std::chrono::steady_clock::now();
          const auto v = occ[c]->evaluate(p, nullptr);
          configs[c].ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          for (std::size_t i = 0; i < v.size(); ++i) {
            if (ref[i].rays == 0) continue;  // facing away: exact zero either way
            const double e = std::abs(v[i].sunlit_fraction - ref[i].sunlit_fraction);
            configs[c].worst = std::max(configs[c].worst, e);
            configs[c].sum += e;
            ++configs[c].n;
          }
        }
      }
    }
  }
  std::printf("%d frames (3 scenes x 2 days, every 30 min with the sun up)\n\n", frames);
  std::printf("| pane samples | sun-disk samples | worst error | mean error | ms per frame |\n|---|---|---|---|---|\n");
  for (const Config& c : configs)
    std::printf("| %d | %d | %.4f | %.5f | %.3f |\n", c.shadow, c.sun, c.worst, c.n ? c.sum / c.n : 0.0, c.ms / std::max(1, frames));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--side-by-side") == 0) return side_by_side();
  return vitrail::bench::main(argc, argv, accuracy_table);
}
