//! The Foxglove log of a run, written with the official Foxglove SDK (`foxglove` crate):
//! protobuf messages with the published `foxglove.*` descriptors, and each vehicle's [`Sample`]
//! rows (`#[derive(foxglove::Encode)]`) for the Plot panel.
//!
//! Channels (the same in an MCAP file and in the live view, see `live`):
//!
//! | topic | schema | what |
//! |---|---|---|
//! | `/tf` | `foxglove.FrameTransforms` | `world → target`, `world → obstacle/NAME`, `world → VEHICLE`, every sample |
//! | `/scene` | `foxglove.SceneUpdate` | the static scene: the path in the `target` frame, each obstacle's reactive and repulsive circles in its frame, a marker per vehicle |
//! | `/trails` | `foxglove.SceneUpdate` | each vehicle's trail so far, in `world` |
//! | `/vehicle/NAME/state` | `sample.Sample` | the [`Sample`] row (its protobuf schema derived from it), every sample |
//! | `/vehicle/NAME/plant` | `sample.PlantSample` | a fixed-wing's or a boat's model state (bank, bank command, yaw rate, rudder, gust), every sample; no such channel for a unicycle |
//! | `/team` | `sample.TeamSample` | with `[coordination]`: the spacing error and each vehicle's phase, place error and radius correction, every sample |
//! | `/team/links` | `foxglove.SceneUpdate` | with `[coordination]`: a line from each vehicle to each neighbour it hears, in `world`, every sample |
//!
//! **Scenes that survive seeking.** The 3D panel keeps a scene entity "until it is replaced or
//! deleted" when its `lifetime` is zero, and an entity "replaces any prior entity on the same
//! topic with the same `id`" (`foxglove.SceneEntity` documentation). After a seek the app
//! restores each topic from the latest message before the new time, so every message here is
//! complete on its own: `/scene` carries the whole static scene (entities frame-locked, so they
//! follow their moving frames), re-sent every [`SCENE_PERIOD_S`] so that a live viewer who
//! connects late gets it too; `/trails` carries each vehicle's whole trail (one entity per
//! vehicle, replaced at every update) rather than pieces that a seek would lose.
//!
//! Log time is simulated time (ns from the start); the output is byte-identical from run to run
//! (single-threaded zstd, no wall-clock time, channels and schemas written in first-use order).

use std::collections::BTreeMap;
use std::io::{Cursor, Write};
use std::path::Path;
use std::sync::Arc;

use foxglove::messages::{
    ArrowPrimitive, Color, FrameTransform, FrameTransforms, LinePrimitive, Point3, Pose,
    Quaternion, SceneEntity, SceneUpdate, Timestamp, Vector3, line_primitive,
};
use foxglove::{Channel, Context, FoxgloveError, McapCompression, McapWriteOptions};

use crate::plant::Plant;
use crate::run::RunResult;
use crate::sample::{PlantSample, Sample, TeamSample};
use crate::scenario::{Scenario, TARGET, WORLD};
/// Seconds between re-sends of the static scene.
pub const SCENE_PERIOD_S: f64 = 10.0;
/// Seconds between trail updates.
pub const TRAIL_PERIOD_S: f64 = 1.0;
/// Seconds between the points of a trail (or every logged sample if they are further apart).
pub const TRAIL_SPACING_S: f64 = 0.5;

pub(crate) fn nanos(t: f64) -> u64 {
    (t * 1e9).round().max(0.0) as u64
}

fn stamp(ns: u64) -> Timestamp {
    Timestamp::new((ns / 1_000_000_000) as u32, (ns % 1_000_000_000) as u32)
}

const fn rgb(r: f32, g: f32, b: f32) -> Color {
    Color {
        r: r as f64,
        g: g as f64,
        b: b as f64,
        a: 1.0,
    }
}

const PATH_COLOR: Color = rgb(0.1, 0.6, 0.2);
const REACTIVE_COLOR: Color = rgb(1.0, 0.6, 0.0);
/// The links between coordinated neighbours.
const LINK_COLOR: Color = rgb(0.5, 0.5, 0.5);
const REPULSIVE_COLOR: Color = rgb(0.9, 0.1, 0.1);
fn vehicle_color(i: usize) -> Color {
    let [r, g, b] = crate::figure::vehicle_colour(i);
    rgb(r, g, b)
}

fn obstacle_frame(name: &str) -> String {
    format!("obstacle/{name}")
}

/// A line through the planar `points` (m) at z = 0, closed back to the first point if `closed`.
fn line(
    points: impl IntoIterator<Item = [f64; 2]>,
    closed: bool,
    color: Color,
    thickness: f64,
) -> LinePrimitive {
    let kind = if closed {
        line_primitive::Type::LineLoop
    } else {
        line_primitive::Type::LineStrip
    };
    LinePrimitive {
        r#type: kind as i32,
        thickness,
        points: points
            .into_iter()
            .map(|[x, y]| Point3 { x, y, z: 0.0 })
            .collect(),
        color: Some(color),
        ..LinePrimitive::default()
    }
}

fn circle(radius: f64, segments: usize, color: Color, thickness: f64) -> LinePrimitive {
    let points = (0..segments).map(|k| {
        let (s, c) = (std::f64::consts::TAU * k as f64 / segments as f64).sin_cos();
        [radius * c, radius * s]
    });
    line(points, true, color, thickness)
}

/// An entity that stays until replaced (zero `lifetime`) and follows its frame.
fn entity(ns: u64, frame: &str, id: String, frame_locked: bool) -> SceneEntity {
    SceneEntity {
        timestamp: Some(stamp(ns)),
        frame_id: frame.to_string(),
        id,
        lifetime: None,
        frame_locked,
        ..SceneEntity::default()
    }
}

fn transform(ns: u64, child: String, x: f64, y: f64, yaw: f64) -> FrameTransform {
    let (s, c) = (yaw / 2.0).sin_cos();
    FrameTransform {
        timestamp: Some(stamp(ns)),
        parent_frame_id: WORLD.to_string(),
        child_frame_id: child,
        translation: Some(Vector3 { x, y, z: 0.0 }),
        rotation: Some(Quaternion {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        }),
    }
}

/// The channels of a run's log on one [`Context`]; every sink of the context (an MCAP writer,
/// a WebSocket server) receives what is logged on them.
pub struct Channels {
    tf: Channel<FrameTransforms>,
    scene: Channel<SceneUpdate>,
    trails: Channel<SceneUpdate>,
    states: Vec<Channel<Sample>>,
    plants: Vec<Option<Channel<PlantSample>>>,
    /// With `[coordination]`: `/team` and `/team/links`.
    team: Option<(Channel<TeamSample>, Channel<SceneUpdate>)>,
}

impl Channels {
    /// Advertises the channels of `scenario`'s log on `ctx`.
    pub fn new(ctx: &Arc<Context>, scenario: &Scenario) -> Self {
        Self {
            tf: ctx.channel_builder("/tf").build(),
            scene: ctx.channel_builder("/scene").build(),
            trails: ctx.channel_builder("/trails").build(),
            states: scenario
                .vehicles()
                .iter()
                .map(|v| {
                    ctx.channel_builder(format!("/vehicle/{}/state", v.name))
                        .build()
                })
                .collect(),
            plants: scenario
                .vehicles()
                .iter()
                .map(|v| {
                    (v.plant != Plant::Unicycle).then(|| {
                        ctx.channel_builder(format!("/vehicle/{}/plant", v.name))
                            .build()
                    })
                })
                .collect(),
            team: scenario.coordination().map(|_| {
                (
                    ctx.channel_builder("/team").build(),
                    ctx.channel_builder("/team/links").build(),
                )
            }),
        }
    }

    /// Logs the `k`-th team sample (`team`) and the links between the vehicles at their `k`-th
    /// samples (`vehicles[i]`, vehicle `i`'s) at log time `ns`, for a coordinated team.
    pub fn log_team(
        &self,
        scenario: &Scenario,
        team: &[TeamSample],
        vehicles: &[&[Sample]],
        k: usize,
        ns: u64,
    ) {
        let (Some((channel, links)), Some(c), Some(sample)) =
            (&self.team, scenario.coordination(), team.get(k))
        else {
            return;
        };
        let at = foxglove::PartialMetadata::with_log_time;
        channel.log_with_meta(sample, at(ns));
        let mut e = entity(ns, WORLD, "links".to_string(), false);
        for (i, heard) in c.neighbours.iter().enumerate() {
            for &j in heard {
                let (a, b) = (&vehicles[i][k], &vehicles[j][k]);
                e.lines
                    .push(line([[a.x, a.y], [b.x, b.y]], false, LINK_COLOR, 0.05));
            }
        }
        let update = SceneUpdate {
            entities: vec![e],
            ..SceneUpdate::default()
        };
        links.log_with_meta(&update, at(ns));
    }

    /// Logs the `k`-th model state of every vehicle that has one (`plants[i]`, vehicle `i`'s
    /// so far) at log time `ns`.
    pub fn log_plant(&self, plants: &[&[PlantSample]], k: usize, ns: u64) {
        for (p, ch) in plants.iter().zip(&self.plants) {
            if let (Some(ch), Some(sample)) = (ch, p.get(k)) {
                ch.log_with_meta(sample, foxglove::PartialMetadata::with_log_time(ns));
            }
        }
    }

    /// Logs the `k`-th sample of every vehicle (`vehicles[i]`, vehicle `i`'s samples so far):
    /// the transforms, the state rows, and the scene and the trails when due (the trails
    /// always at the `last` sample of a run).
    pub fn log_sample(
        &self,
        scenario: &Scenario,
        vehicles: &[&[Sample]],
        k: usize,
        last: bool,
        state: &mut LogState,
    ) {
        let t = vehicles[0][k].t;
        let ns = nanos(t);
        let at = |m| foxglove::PartialMetadata::with_log_time(m);
        self.tf
            .log_with_meta(&transforms(scenario, vehicles, k, ns), at(ns));
        for (s, ch) in vehicles.iter().zip(&self.states) {
            ch.log_with_meta(&s[k], at(ns));
        }
        if t + 1e-9 >= state.next_scene {
            self.scene
                .log_with_meta(&static_scene(scenario, &state.path_lines, ns), at(ns));
            state.next_scene += SCENE_PERIOD_S;
        }
        if t + 1e-9 >= state.next_trail || last {
            let entities = vehicles
                .iter()
                .zip(scenario.vehicles())
                .enumerate()
                .map(|(i, (s, v))| {
                    // Every `stride`-th sample, and the current one.
                    let pts = (0..k)
                        .step_by(state.stride)
                        .chain([k])
                        .map(|j| [s[j].x, s[j].y]);
                    let mut e = entity(ns, WORLD, format!("trail/{}", v.name), false);
                    e.lines.push(line(pts, false, vehicle_color(i), 0.1));
                    e
                })
                .collect();
            let trails = SceneUpdate {
                entities,
                ..SceneUpdate::default()
            };
            self.trails.log_with_meta(&trails, at(ns));
            state.next_trail += TRAIL_PERIOD_S;
        }
    }
}

/// What logging a run sample by sample carries from one sample to the next: the path's lines
/// (drawn once), when the next scene and trail are due, and the trails' stride.
#[derive(Clone, Debug)]
pub struct LogState {
    path_lines: Vec<crate::contour::Polyline>,
    stride: usize,
    next_scene: f64,
    next_trail: f64,
}

impl LogState {
    /// Before the first sample of a run of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        let log_dt = scenario.log_every() as f64 * scenario.dt();
        Self {
            path_lines: crate::draw::path_polylines(scenario),
            stride: ((TRAIL_SPACING_S / log_dt).round() as usize).max(1),
            next_scene: 0.0,
            next_trail: 0.0,
        }
    }
}

fn transforms(scenario: &Scenario, vehicles: &[&[Sample]], k: usize, ns: u64) -> FrameTransforms {
    let t = vehicles[0][k].t;
    let target = scenario.target().state_at(t);
    let mut tf = vec![transform(
        ns,
        TARGET.to_string(),
        target.position.x,
        target.position.y,
        target.heading,
    )];
    for (o, name) in scenario.obstacles().iter().zip(scenario.obstacle_names()) {
        let c = o.center_at(t);
        tf.push(transform(ns, obstacle_frame(name), c.x, c.y, 0.0));
    }
    for (s, v) in vehicles.iter().zip(scenario.vehicles()) {
        let s = &s[k];
        tf.push(transform(ns, v.name.clone(), s.x, s.y, s.psi));
    }
    FrameTransforms { transforms: tf }
}

fn static_scene(
    scenario: &Scenario,
    path_lines: &[crate::contour::Polyline],
    ns: u64,
) -> SceneUpdate {
    let mut path = entity(ns, TARGET, "path".to_string(), true);
    for pl in path_lines {
        path.lines
            .push(line(pl.points.iter().copied(), pl.closed, PATH_COLOR, 0.15));
    }
    let mut entities = vec![path];
    for (o, name) in scenario.obstacles().iter().zip(scenario.obstacle_names()) {
        let mut e = entity(ns, &obstacle_frame(name), obstacle_frame(name), true);
        e.lines
            .push(circle(o.reactive_radius(), 96, REACTIVE_COLOR, 0.1));
        e.lines
            .push(circle(o.repulsive_radius(), 64, REPULSIVE_COLOR, 0.15));
        entities.push(e);
    }
    for (i, v) in scenario.vehicles().iter().enumerate() {
        let mut e = entity(ns, &v.name, format!("vehicle/{}", v.name), true);
        e.arrows.push(ArrowPrimitive {
            pose: Some(Pose {
                position: Some(Vector3::default()),
                orientation: Some(Quaternion {
                    w: 1.0,
                    ..Quaternion::default()
                }),
            }),
            shaft_length: 1.2,
            shaft_diameter: 0.3,
            head_length: 0.8,
            head_diameter: 0.8,
            color: Some(vehicle_color(i)),
        });
        entities.push(e);
    }
    SceneUpdate {
        entities,
        ..SceneUpdate::default()
    }
}

/// Records `result` (a run of `scenario`) on `ctx`, whose channels `channels` are, into an MCAP
/// file in memory: zstd chunks, metadata records `scenario` (name, TOML text, generator) and
/// `report` (the JSON report), then the messages in log-time order; `pace(ns)` is called
/// before those of each sample, with its log time (a live view waits there). Every other sink
/// of `ctx` receives the same messages.
pub fn record(
    ctx: &Arc<Context>,
    channels: &Channels,
    scenario: &Scenario,
    result: &RunResult,
    mut pace: impl FnMut(u64),
) -> Result<Vec<u8>, FoxgloveError> {
    let options = McapWriteOptions::new()
        .compression(Some(McapCompression::Zstd))
        .chunk_size(Some(1 << 20))
        // Multithreaded zstd frames differ from single-threaded ones, and the default thread
        // count depends on the machine; one thread keeps the bytes the same everywhere.
        .compression_threads(0)
        .profile("");
    let mcap = ctx
        .mcap_writer_with_options(options)
        .create(Cursor::new(Vec::new()))?;
    mcap.write_metadata(
        "scenario",
        BTreeMap::from([
            ("name".to_string(), scenario.name().to_string()),
            ("toml".to_string(), scenario.source.clone()),
            (
                "generator".to_string(),
                format!("gvf {}", env!("CARGO_PKG_VERSION")),
            ),
        ]),
    )?;
    let report = serde_json::to_string_pretty(&result.report)
        .map_err(|e| FoxgloveError::EncodeError(e.to_string()))?;
    mcap.write_metadata("report", BTreeMap::from([("json".to_string(), report)]))?;
    let vehicles: Vec<&[Sample]> = result.vehicles.iter().map(|v| &v.samples[..]).collect();
    let plants: Vec<&[PlantSample]> = result.vehicles.iter().map(|v| &v.plant[..]).collect();
    let mut state = LogState::new(scenario);
    let n = vehicles.first().map_or(0, |s| s.len());
    for k in 0..n {
        pace(nanos(vehicles[0][k].t));
        channels.log_sample(scenario, &vehicles, k, k + 1 == n, &mut state);
        channels.log_plant(&plants, k, nanos(vehicles[0][k].t));
        channels.log_team(
            scenario,
            &result.team,
            &vehicles,
            k,
            nanos(vehicles[0][k].t),
        );
    }
    Ok(mcap.close()?.into_inner())
}

/// Builds the MCAP log of `result` (a run of `scenario`) in memory. The same inputs give the
/// same bytes.
pub fn mcap_bytes(scenario: &Scenario, result: &RunResult) -> Result<Vec<u8>, FoxgloveError> {
    let ctx = Context::new();
    let channels = Channels::new(&ctx, scenario);
    record(&ctx, &channels, scenario, result, |_| {})
}

/// Builds the log and writes it to `path` atomically: into a temporary file beside it
/// (`tempfile`), then renamed over it, so a failure never leaves a partial file and never
/// clobbers an existing one. (The command line commits several outputs at once: gvf-cli's
/// `output.rs`.)
pub fn write_mcap(scenario: &Scenario, result: &RunResult, path: &Path) -> Result<u64, String> {
    let bytes = mcap_bytes(scenario, result).map_err(|e| format!("building the log: {e}"))?;
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    new_temporary(dir)
        .and_then(|mut tmp| {
            tmp.write_all(&bytes)?;
            tmp.persist(path).map_err(|e| e.error)
        })
        .map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    Ok(bytes.len() as u64)
}

/// A temporary file in `dir` for an output that is renamed into place when complete: named
/// `.gvf` and six random characters (short, so a 255-byte output name still fits), with the
/// permissions a new file gets (0666 less the umask, not tempfile's private 0600).
pub fn new_temporary(dir: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let mut b = tempfile::Builder::new();
    b.prefix(".gvf");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o666));
    }
    b.tempfile_in(dir)
}
