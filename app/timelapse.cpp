// The time-lapse engine's run (app/timelapse.h): its instants, the manifest's settings, the series pass
// (CPU: panes.csv, charts, exposure keys) and the frames pass (GPU, timelapse_frames.cpp); the merge is
// timelapse_merge.cpp.
#include "app/timelapse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/series_pass.h"
#include "app/timelapse_common.h"
#include "app/timelapse_sensors.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/solar.h"
#include "core/text.h"
#include "vitrail/version.h"

namespace vitrail::app {

namespace timelapse {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One panes.csv row (core/csv.h: names of any length, quoted when they hold a comma or a quote).
std::string pane_row(const SeriesFrame& f, const Scene& scene, std::size_t i, const std::string& utc, const std::string& local) {
  const PaneSample& p = f.panes[i];
  return csv_row({utc, local, fixed(f.sun.azimuth_deg, 4), fixed(f.sun.elevation_deg, 4), scene.panes[i].id, scene.panes[i].glass,
                  fixed(p.sunlit_fraction, 4), fixed(p.sky_view, 4), g6(p.luminance_cd_m2), g6(p.illuminance_lux), g6(p.rgb.r),
                  g6(p.rgb.g), g6(p.rgb.b)});
}

// ------------------------------------------------------------------------------------- the instants

/// The run's day, its sun events (whole seconds, as the manifest writes them: a merge rebuilds the
/// same charts) and its instants, --from to --to inclusive.
struct Instants {
  CivilDate date;
  Interval day;
  SunEvents events;
  std::optional<Instant> rise, set, transit;
  Instant from, to;                ///< --from and --to resolved (the last instant may fall before `to`)
  std::vector<Instant> all;        ///< of the whole run
  std::vector<std::size_t> mine;   ///< the indices of this shard (all without --shard)
  std::string note;                ///< polar day/night with a default end: said once the run starts
};

Instant clock_instant(const DayClock& c, CivilDate date, const Zone& zone) {
  const auto midnight = days_from_civil(date);
  if (c.offset) return Instant{midnight.time_since_epoch()} + c.since_midnight - *c.offset;
  return zone.to_utc(LocalTime{midnight.time_since_epoch()} + c.since_midnight, Choose::earliest);
}

/// A dated --from/--to: its offset, or the zone's. A reading that a DST change skips or repeats is
/// refused (an HH:MM reading takes the earlier instant; a dated one names a moment, so it must be one).
Instant dated_instant(const DayClock& c, const char* what, const Zone& zone) {
  if (c.offset) return Instant{c.local.time_since_epoch() - *c.offset};
  const Instant early = zone.to_utc(c.local, Choose::earliest), late = zone.to_utc(c.local, Choose::latest);
  const std::string head = "--" + std::string(what) + " '" + clip_for_message(c.text) + "': ";
  if (early != late)
    throw InputError(head + "the reading occurs twice in " + zone.name() + " (the clocks go back); give its offset: " +
                     format_iso8601(early, zone) + " or " + format_iso8601(late, zone));
  if (zone.to_local(early) != c.local)
    throw InputError(head + "the reading does not exist in " + zone.name() + " (the clocks jump forward to " +
                     format_iso8601(early, zone) + "); give a reading outside the jump, or an offset");
  return early;
}

/// The day's sunrise and sunset are those around its transit (core/solar.h day_sun_events), so a
/// sunset after local midnight (Reykjavik in June) belongs to the day; whole seconds.
void day_events(Instants& r, const SolarCalculator& calc) {
  const auto whole = [](std::optional<Instant> t) { return t ? std::optional<Instant>(date::round<std::chrono::seconds>(*t)) : t; };
  const DaySunEvents day = day_sun_events(r.events, calc);
  r.transit = whole(day.transit);
  r.rise = whole(day.sunrise);
  r.set = whole(day.sunset);
}

Instants plan_instants(const TimelapseSettings& o, const FramePipeline& pipeline, const Zone& zone, const std::string& site) {
  Instants r;
  const auto dated = [](const std::optional<DayClock>& c) { return c && c->kind == DayClock::Kind::datetime; };
  std::optional<Instant> from_at, to_at;
  if (dated(o.from)) from_at = dated_instant(*o.from, "from", zone);
  if (dated(o.to)) to_at = dated_instant(*o.to, "to", zone);
  // The run's date names the day of sunrise, sunset, HH:MM readings and the default window.
  if (o.date) {
    r.date = *o.date;
    if (from_at && local_date(*from_at, zone) != r.date)
      throw InputError("--from '" + clip_for_message(o.from->text) + "' is on " + format_date(local_date(*from_at, zone)) + " in " +
                       zone.name() + ", not on --date " + format_date(r.date) +
                       " (--date names the day of sunrise, sunset and HH:MM readings; leave it out or make them agree)");
  } else if (from_at) {
    r.date = local_date(*from_at, zone);
  } else if (to_at) {
    r.date = local_date(*to_at, zone);
  } else {
    r.date = local_date(date::floor<Microseconds>(std::chrono::system_clock::now()), zone);
  }
  r.day = local_day(r.date, zone);
  r.events = sun_events(r.day, pipeline.solar());
  const SunEvents& ev = r.events;
  day_events(r, pipeline.solar());
  if (ev.state != DayState::normal && (!o.from || !o.to)) {
    const bool polar_day = ev.state == DayState::polar_day;
    const char* span = !o.from && !o.to ? "the run spans the whole local day"
                       : !o.from        ? "the run starts with the local day"
                                        : "the run ends with the local day";
    r.note = "vitrail: note: polar " + std::string(polar_day ? "day" : "night") + " at " + site + " on " + format_date(r.date) +
             ": the sun does not " + (polar_day ? "set" : "rise") + "; " + span + "\n";
  }
  const Microseconds step = o.step.value;
  const auto resolve = [&](const std::optional<DayClock>& c, bool is_from) -> Instant {
    const char* what = is_from ? "from" : "to";
    if (c && (c->kind == DayClock::Kind::sunrise || c->kind == DayClock::Kind::sunset)) {
      const auto& e = c->kind == DayClock::Kind::sunrise ? r.rise : r.set;
      if (!e) throw InputError("--" + std::string(what) + " " + c->text + ": there is none on " + format_date(r.date) + " (" + std::string(to_string(ev.state)) + ")");
      return *e;
    }
    if (c && c->kind == DayClock::Kind::datetime) return is_from ? *from_at : *to_at;
    if (c) return clock_instant(*c, r.date, zone);
    // The default span, sunrise − 1 h to sunset + 1 h, widened to whole steps from local midnight
    // (06:55:25 becomes 06:55 at 5 min), so that every instant falls on a round clock time. Within the
    // local day it stops at the day's ends; a sunrise before the day or a sunset after it (past
    // midnight) takes its whole hour beyond.
    const Interval& day = r.day;
    const auto floor_step = [&](Instant t) {
      const auto n = (t - day.begin) / step;
      return day.begin + (n * step > t - day.begin ? n - 1 : n) * step;  // toward the past before midnight too
    };
    const auto ceil_step = [&](Instant t) { return floor_step(t) == t ? t : floor_step(t) + step; };
    const bool normal = ev.state == DayState::normal;
    if (is_from) {
      if (!r.rise || !normal) return day.begin;
      const Instant t = floor_step(*r.rise - std::chrono::hours{1});
      return *r.rise < day.begin ? t : std::max(day.begin, t);
    }
    if (!r.set || !normal) return day.end - step;
    const Instant t = ceil_step(*r.set + std::chrono::hours{1});
    return *r.set >= day.end ? t : std::min(day.end - step, t);
  };
  const Instant from = r.from = resolve(o.from, true), to = r.to = resolve(o.to, false);
  if (to < from) {
    const bool clock_to = o.to && o.to->kind == DayClock::Kind::clock;
    throw InputError("--to is before --from: " + format_iso8601(to, zone) + " is before " + format_iso8601(from, zone) +
                     (clock_to ? " (HH:MM is on the run's date; a run past midnight takes a dated --to, e.g. " +
                                     format_date(next_day(r.date)) + "T" + format_local_clock(to, zone, false) + ")"
                               : ""));
  }
  const auto count = static_cast<std::size_t>((to - from) / step) + 1;
  if (count > kMaxInstants)
    throw InputError("--step " + clip_for_message(o.step.text) + " gives " + std::to_string(count) + " instants from " +
                     format_iso8601(from, zone) + " to " + format_iso8601(to, zone) + "; the limit is " + std::to_string(kMaxInstants));
  for (Instant t = from; t <= to; t += step) r.all.push_back(t);
  for (std::size_t i = 0; i < r.all.size(); ++i)
    if (!o.shard || o.shard->holds(i)) r.mine.push_back(i);
  return r;
}

// ------------------------------------------------------------------------------------- the settings

/// What the run makes, after the defaults and ffmpeg's presence are settled.
struct Outputs {
  bool exr = false, png = false;   ///< png: asked for, or needed by the MP4
  bool mp4 = false;                ///< made by this run (not in a shard, not without ffmpeg)
  bool frames() const { return exr || png; }
  double fps = 24;
};

Outputs plan_outputs(const TimelapseSettings& o, std::size_t instants) {
  Outputs out;
  const bool ffmpeg = on_path("ffmpeg"), want_mp4 = o.frames.has(FrameSet::mp4);
  // One note, once: a shard never encodes, so ffmpeg matters only at the merge.
  if (want_mp4 && o.shard) std::fprintf(stderr, "vitrail: note: timelapse.mp4 is made when the shards are merged\n");
  else if (want_mp4 && !ffmpeg) std::fprintf(stderr, "vitrail: note: ffmpeg is not on PATH, so no timelapse.mp4 is made\n");
  out.mp4 = want_mp4 && ffmpeg && !o.shard;
  out.exr = o.frames.has(FrameSet::exr);
  out.png = o.frames.has(FrameSet::png) || out.mp4;
  // MP4: the instants a second; by default the run lasts about 20 s (6 a second for a 5-minute day).
  out.fps = o.fps ? *o.fps : std::clamp(std::round(static_cast<double>(instants) / 20.0), 1.0, 30.0);
  return out;
}

/// The manifest's "settings": what --resume and --merge compare (the user's spellings where they have one).
json settings_json(const TimelapseSettings& o, const Scene& scene, const FramePipeline& pipeline, const Instants& in,
                   const Zone& zone, const Outputs& out) {
  json s;
  s["scene"] = scene.file.string();
  s["date"] = format_date(in.date);
  s["from"] = format_iso8601(in.from, zone);
  s["to"] = format_iso8601(in.to, zone);
  s["step"] = o.step.text;
  s["fidelity"] = scene.fidelity.to_string();
  s["optics"] = std::string(to_string(o.optics));
  if (o.sky.kind != SkyKind::clear) s["sky"] = o.sky.to_string();
  s["grid"] = pipeline.optics().grid().name();
  s["frames"] = o.frames.to_string();
  s["width"] = o.width;
  s["height"] = o.height;
  s["exposure"] = o.exposure.to_string();
  if (o.adaptation == AdaptationMode::none) s["adaptation"] = "none";
  if (o.glare != kGlareDefaultAge) s["glare"] = glare_to_string(o.glare);
  if (o.false_color || o.false_color_range) s["false_color"] = o.false_color_range ? o.false_color_range->text : "auto";
  if (o.frames.has(FrameSet::mp4)) s["fps"] = out.fps;
  s["shard"] = o.shard ? json(o.shard->to_string()) : json(nullptr);
  if (o.sensors) s["sensors"] = {{"grid_m", o.sensors->grid_m}, {"height_m", o.sensors->height_m}};
  if (o.site) {
    const Observer& ob = o.site->observer;
    s["site"] = {{"name", o.site->name}, {"latitude", ob.latitude_deg}, {"longitude", ob.longitude_deg},
                 {"elevation_m", ob.elevation_m}, {"timezone", o.site->zone}};
  }
  if (o.camera) {
    const Camera& c = *o.camera;
    s["camera"] = {{"position", {c.position.x, c.position.y, c.position.z}},
                   {"look_at", {c.look_at.x, c.look_at.y, c.look_at.z}}, {"fov", c.fov_deg}};
  }
  return s;
}

// ----------------------------------------------------------------------------------- the series pass

struct SeriesDone {
  json instants = json::array();              ///< the manifest's, this run's share
  std::vector<std::optional<double>> keys;    ///< per instant of the whole run, when metered
  std::vector<double> sun_elevation_deg;      ///< per instant of the whole run, when metered
};

/// Pass 1 (CPU): panes.csv (and a shard's luminance.csv), the charts and the exposure keys. The
/// automatic exposures meter every instant of the run, not only this shard's, so that shards and
/// resumed runs pick the same EV100s (docs/rendering.md "Display").
SeriesDone run_series(const TimelapseSettings& o, const Scene& scene, const FramePipeline& pipeline, const Instants& in,
                      const Zone& zone, const Outputs& out, const fs::path& dir,
                      const std::function<void(const char*, std::size_t, std::size_t)>& report, SensorsPass* sensors) {
  const bool meter = out.frames() && o.exposure.automatic();
  std::string csv = kCsvHeader, series = kSeriesHeader;
  Chart chart;
  chart.context.site = scene.site.name;
  chart.context.date = format_date(in.date);
  chart.context.zone = scene.site.zone;
  chart.context.day_state = std::string(to_string(in.events.state));
  if (in.rise) chart.context.sunrise_h = local_hours(*in.rise, in.day.begin);
  if (in.transit) chart.context.transit_h = local_hours(*in.transit, in.day.begin);
  if (in.set) chart.context.sunset_h = local_hours(*in.set, in.day.begin);
  std::vector<Instant> events;
  for (const auto& e : {in.rise, in.transit, in.set})
    if (e) events.push_back(*e);
  chart_time_axis(chart.context, in.date, in.day.begin, in.all, events, zone);
  chart_scene(chart, scene);
  SeriesDone r;
  std::optional<ExposureMeter> meter_of;
  if (meter) meter_of.emplace(scene, scene.camera, pipeline.features(), o.width, o.height);
  r.keys.resize(in.all.size());
  r.sun_elevation_deg.resize(in.all.size());
  std::vector<bool> is_mine(in.all.size(), false);
  for (std::size_t i : in.mine) is_mine[i] = true;
  series_pass(
      pipeline, in.all, meter_of ? &*meter_of : nullptr,
      [&](std::size_t i) {
        report("series", i, in.all.size());
        return true;
      },
      [&](std::size_t i) { return static_cast<bool>(is_mine[i]); },
      [&](const SeriesInstant& s) {
        const std::size_t i = s.index;
        if (meter) r.keys[i] = s.key, r.sun_elevation_deg[i] = s.frame.sun.elevation_deg;
        if (!s.series) return;
        const SeriesFrame& f = *s.series;
        const std::string utc = format_iso8601(s.t, Zone::utc()), local = format_iso8601(s.t, zone);
        if (sensors) {
          char title[240];
          std::snprintf(title, sizeof title, "%s, %s, sun azimuth %.1f deg elevation %.1f deg, sensors %.2f m above the floor",
                        scene.site.name.c_str(), local.c_str(), f.sun.azimuth_deg, f.sun.elevation_deg, o.sensors->height_m);
          sensors->add(i, utc, local, format_local_clock(s.t, zone, false), title, s.frame);
        }
        for (std::size_t p = 0; p < scene.panes.size(); ++p) {
          csv += pane_row(f, scene, p, utc, local);
          chart.curves[p].luminance_cd_m2.push_back(f.panes[p].luminance_cd_m2);
          if (o.shard) series += std::to_string(i) + "," + std::to_string(p) + "," + round_trip(f.panes[p].luminance_cd_m2) + "\n";
        }
        chart.context.hours.push_back(local_hours(s.t, in.day.begin));
        chart.sun.push_back({local_hours(s.t, in.day.begin), f.sun.azimuth_deg, f.sun.elevation_deg});
        json files = json::array();
        if (out.exr) files.push_back(frame_stem(i) + ".exr");
        if (out.png) files.push_back(frame_stem(i) + ".png");
        r.instants.push_back({{"index", i}, {"utc", utc}, {"local", local}, {"sun_azimuth", f.sun.azimuth_deg},
                              {"sun_elevation", f.sun.elevation_deg}, {"frames", files}});
      });
  write_text_file(dir / "panes.csv", csv);
  if (o.shard) write_text_file(dir / kSeriesFile, series);
  if (!o.shard) write_charts(dir, chart);
  return r;
}

/// The EV100 of each instant (a frame without light, or a day without any, is black at any EV100: 0).
std::vector<double> exposures(const ExposureSetting& exposure, const std::vector<Instant>& instants,
                              const SeriesDone& series) {
  const std::vector<std::optional<double>>& keys = series.keys;
  std::vector<double> ev100(instants.size(), exposure.ev100);
  if (exposure.mode == ExposureSetting::Mode::auto_fixed) {
    ev100.assign(instants.size(), fixed_ev100(keys, series.sun_elevation_deg).value_or(0.0));
  } else if (exposure.mode == ExposureSetting::Mode::adapt) {
    std::vector<double> seconds;
    for (Instant t : instants) seconds.push_back(std::chrono::duration<double>(t - instants.front()).count());
    const auto adapted = adapted_ev100(keys, seconds, exposure.adapt_seconds);
    for (std::size_t i = 0; i < instants.size(); ++i) ev100[i] = adapted[i].value_or(0.0);
  }
  return ev100;
}

// -------------------------------------------------------------------------------------------- run

void run_single(const TimelapseSettings& o) {
  const auto t_start = Clock::now();
  if (o.force && o.resume) throw InputError("--force and --resume exclude each other: --resume continues the run in --out, --force replaces it");
  if (o.sky.kind == SkyKind::epw && !o.sky.weather) throw InputError("--sky epw needs --weather FILE.epw");
  Scene scene = load_scene(o.scene);
  if (o.fidelity) scene.fidelity = *o.fidelity;
  if (o.site) scene.site = *o.site;
  if (o.camera) scene.camera = *o.camera;
  const Zone zone = Zone::parse(scene.site.zone);
  FrameOptions fo;
  fo.optics = o.optics;
  fo.sky = o.sky;
  const FramePipeline pipeline(scene, fo);
  const Instants in = plan_instants(o, pipeline, zone, scene.site.name);
  const Outputs out = plan_outputs(o, in.all.size());
  const json settings = settings_json(o, scene, pipeline, in, zone, out);
  // --sensors: the grid is built (and the scene's interior checked) before anything is written.
  if (o.sensors && o.shard) throw InputError("--sensors and --shard exclude each other: the plans share one lux scale over the whole run");
  std::unique_ptr<SensorsPass> sensors;
  if (o.sensors) sensors = std::make_unique<SensorsPass>(scene, *o.sensors, in.all.size());
  const auto report = [&](const char* pass, std::size_t done, std::size_t total) {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed)) throw InputError("cancelled");
    if (o.progress) o.progress(pass, done, total);
  };

  OutputFolder folder(o.out, o.force);
  const fs::path& dir = folder.dir();
  const fs::path manifest_path = dir / "manifest.json";
  if (o.resume && fs::exists(manifest_path)) {
    const json previous = read_json(manifest_path);
    const std::string diff = settings_difference(previous.value("settings", json::object()), settings);
    if (!diff.empty()) throw InputError("--resume: " + manifest_path.string() + " does not match this run: " + diff);
  } else if (!o.resume) {
    refuse_occupied(folder, ": use --resume to continue it, --force to replace it, or another --out");
  }
  fs::create_directories(dir / "frames");
  std::fputs(in.note.c_str(), stderr);  // after every check of the input: bad input stays one line
  if (o.resume) {  // the temporaries of a killed run (frames/NNNNN.png.tmp-PID …)
    remove_stale_temporaries(dir);
    remove_stale_temporaries(dir / "frames");
  }

  json manifest;
  manifest["vitrail"] = kVersion;
  manifest["complete"] = false;
  manifest["settings"] = settings;
  manifest["instants_total"] = in.all.size();  // of the whole run, every shard: the merge checks coverage
  manifest["site"] = {{"name", scene.site.name}, {"latitude", scene.site.observer.latitude_deg},
                      {"longitude", scene.site.observer.longitude_deg}, {"elevation_m", scene.site.observer.elevation_m},
                      {"timezone", scene.site.zone}};
  const auto iso = [&](const std::optional<Instant>& t) { return t ? json(format_iso8601(*t, zone)) : json(nullptr); };
  manifest["day"] = {{"state", to_string(in.events.state)}, {"sunrise", iso(in.rise)}, {"transit", iso(in.transit)}, {"sunset", iso(in.set)}};
  write_text_file(manifest_path, manifest.dump(2) + "\n");  // a killed run leaves the settings for --resume

  const auto t_series = Clock::now();
  if (sensors) sensors->begin(dir);
  SeriesDone series = run_series(o, scene, pipeline, in, zone, out, dir, report, sensors.get());
  if (sensors) sensors->finish();
  const double series_s = seconds_since(t_series);
  const std::vector<double> ev100 = exposures(o.exposure, in.all, series);
  if (out.frames())
    for (json& inst : series.instants) inst["ev100"] = ev100[inst["index"].get<std::size_t>()];
  // False colour: one scale for the run, --false-color-range or the run's exposure (the median EV100
  // of the instants when it adapts), so a band means the same luminance in every frame.
  std::optional<FalseColorScale> false_color;
  if (o.false_color_range) false_color = o.false_color_range->value;
  if (o.false_color && !false_color) {
    std::vector<double> sorted = ev100;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    false_color = false_color_scale_for_ev100(sorted.empty() ? 0.0 : sorted[sorted.size() / 2]);
  }

  // Pass 2 (GPU): the frames, rendered while earlier ones are encoded and written.
  const auto t_frames = Clock::now();
  FramesDone frames;
  if (out.frames())
    frames = frames_pass({scene, pipeline, in.all, in.mine, dir, in.date, zone, out.exr, out.png, o.width, o.height, o.jobs, ev100,
                          false_color, o.adaptation, o.false_color || o.false_color_range ? std::nullopt : o.glare, report});
  if (out.mp4) make_mp4(dir, out.fps);
  if (out.mp4 && sensors) make_mp4(dir, out.fps, SensorsPass::kPlanPattern, "plan.mp4");
  const double frames_s = seconds_since(t_frames);

  manifest["complete"] = true;
  // What this run made (an MP4 asked for is absent without ffmpeg, and in a shard).
  manifest["outputs"] = outputs_made(out.exr, out.png, out.mp4, o.shard.has_value());
  if (sensors) {
    manifest["outputs"].insert(manifest["outputs"].end(), {"sensors.csv", "plan-NNNNN.png"});
    if (out.mp4) manifest["outputs"].push_back("plan.mp4");
    manifest["sensors"] = sensors->sensors();
  }
  // One EV100 for the run unless it adapts (then each instant carries its own).
  manifest["ev100"] = out.frames() && o.exposure.mode != ExposureSetting::Mode::adapt ? json(ev100.front()) : json(nullptr);
  manifest["renderer"] = frames.renderer.empty() ? json(nullptr) : json(frames.renderer);
  manifest["instants"] = series.instants;
  manifest["timings"] = {{"series_s", series_s}, {"frames_s", frames_s}, {"total_s", seconds_since(t_start)},
                         {"frames_rendered", frames.rendered}, {"frames_skipped", frames.skipped}};
  write_text_file(manifest_path, manifest.dump(2) + "\n");
  folder.commit();
  std::printf("%s: %zu instants%s, %zu frames rendered (%zu already there), series %.1f s, frames %.1f s\n",
              folder.out().string().c_str(), in.mine.size(),
              o.shard ? (" of " + std::to_string(in.all.size()) + " (shard " + o.shard->to_string() + ")").c_str() : "",
              frames.rendered, frames.skipped, series_s, frames_s);
}

}  // namespace
}  // namespace timelapse

void run_timelapse(const TimelapseSettings& o) {
  if (!o.merge.empty()) timelapse::run_merge(o);
  else timelapse::run_single(o);
}

}  // namespace vitrail::app
