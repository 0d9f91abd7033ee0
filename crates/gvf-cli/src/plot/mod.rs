//! Plots: a run (trajectories, path, obstacles; φ over time) and a sweep (outcome map or
//! metrics against a parameter), drawn with plotters from the figure model of
//! [`gvf_sim::figure`].
//!
//! A run's figure has a title (scenario name and each vehicle's O1 / O2 verdicts), a large top
//! panel in the world frame at equal scale (trajectories, the path — at a few instants when the
//! target frame moves, with the target's track — each obstacle's reactive and repulsive circles
//! and the `hybrid` mode's switch points) and a bottom panel with `|φ|` and the distance
//! estimate `|φ| / ‖∇φ‖` on a log scale. Legends sit in a column on the right of each panel.
//!
//! Text is set in DejaVu Sans, bundled in `assets/` and registered with plotters' `ab_glyph`
//! font support, so the PNG needs no system fonts.

mod bank;
mod legend;
mod phi;
mod raster;
mod sweep;
mod world;

use std::sync::OnceLock;

use gvf_sim::figure::Figure;
use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, Ranged};
use plotters::prelude::*;
use plotters::style::FontStyle;

use legend::draw_legend;
pub(crate) use raster::{Format, render};
use world::world_box;

/// The font family every text of the figure uses.
const FONT: &str = "sans-serif";
/// DejaVu Sans (Bitstream Vera licence, `assets/DejaVuSans-LICENSE.txt`).
static FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

fn register_font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    let register = || plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES);
    DONE.get_or_init(|| register().map_err(|_| "the bundled font cannot be loaded".to_string()))
        .clone()
}

const INK: RGBColor = RGBColor(30, 30, 30);
const GRID_LIGHT: RGBColor = RGBColor(238, 238, 238);
const GRID_BOLD: RGBColor = RGBColor(212, 212, 212);
const PATH_INK: RGBColor = RGBColor(25, 25, 25);
const TARGET_INK: RGBColor = RGBColor(110, 110, 110);
const REACTIVE: RGBColor = RGBColor(230, 145, 0);
const REPULSIVE: RGBColor = RGBColor(205, 30, 35);
const PASS: RGBColor = RGBColor(0, 130, 60);
const FAIL: RGBColor = RGBColor(200, 20, 20);

/// The figure model's colour of vehicle `i`, in bytes.
fn vehicle_colour(i: usize) -> RGBColor {
    // In `0..=1`, so the rounded value fits a byte.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let byte = |c: f32| (c * 255.0).round() as u8;
    let [r, g, b] = gvf_sim::figure::vehicle_colour(i);
    RGBColor(byte(r), byte(g), byte(b))
}

/// Shade of instant `k` of `n` (light → dark) as an opacity.
fn instant_alpha(k: usize, n: usize) -> f64 {
    if n <= 1 {
        1.0
    } else {
        0.25 + 0.75 * k as f64 / (n - 1) as f64
    }
}

const WIDTH: u32 = 1400;
const TITLE_H: u32 = 78;
const LEGEND_W: u32 = 300;
const BOTTOM_H: u32 = 340;
/// Height of the bank panel (fixed-wing runs only).
const BANK_H: u32 = 260;
const MARGIN: u32 = 16;
const X_LABEL_AREA: u32 = 52;
const Y_LABEL_AREA: u32 = 72;
const MIN_PLOT_H: f64 = 420.0;
const MAX_PLOT_H: f64 = 1000.0;

/// A part of the picture drawn on a plotters backend `DB`, in device pixels.
type Area<DB> = DrawingArea<DB, Shift>;
/// A failure to draw on `DB`.
type Failed<DB> = DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>;
/// What drawing on `DB` gives.
type Drawn<DB> = Result<(), Failed<DB>>;

/// A figure laid out: a title block over its charts, with their legends in a column on the
/// right. Sizes in layout pixels, `k` device pixels each.
pub(crate) trait Drawing {
    /// The size, layout pixels.
    fn size(&self) -> (u32, u32);
    /// The title's pieces, each with its colour, and the subtitle.
    fn title(&self) -> (Vec<(String, RGBColor)>, String);
    /// Draws the charts on `charts` and their legends on `legend`, the column on their right.
    fn draw<DB: DrawingBackend>(&self, charts: &Area<DB>, legend: &Area<DB>, k: u32) -> Drawn<DB>;
}

/// Draws `d` on `root`: a white page, the title block, the charts and the legend column.
fn draw_page<DB: DrawingBackend>(d: &impl Drawing, root: &Area<DB>, k: u32) -> Drawn<DB> {
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(TITLE_H * k);
    let (pieces, subtitle) = d.title();
    draw_title(&title, &pieces, &subtitle, k)?;
    let (charts, legend) = body.split_horizontally(body.dim_in_pixel().0 - LEGEND_W * k);
    d.draw(&charts, &legend, k)
}

/// A chart over the ranges `X × Y`.
type Chart<'a, DB, X, Y> = ChartContext<
    'a,
    DB,
    Cartesian2d<<X as AsRangedCoord>::CoordDescType, <Y as AsRangedCoord>::CoordDescType>,
>;

/// A chart on `area` over `x × y` with the figure's margins (`top`: the top one) and label
/// areas.
fn chart<DB: DrawingBackend, X: AsRangedCoord, Y: AsRangedCoord>(
    area: &Area<DB>,
    (x, y): (X, Y),
    top: u32,
    k: u32,
) -> Result<Chart<'_, DB, X, Y>, Failed<DB>> {
    ChartBuilder::on(area)
        .margin(MARGIN * k)
        .margin_top(top * k)
        .x_label_area_size(X_LABEL_AREA * k)
        .y_label_area_size(Y_LABEL_AREA * k)
        .build_cartesian_2d(x, y)
}

/// The grid of a chart in the figure's style: tick labels as [`tick`] at `size` pixels, axis
/// descriptions at `desc_size`.
fn grid<'m, 'a, 'b, X, Y, DB>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    (size, desc_size): (u32, u32),
    k: u32,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
    DB: DrawingBackend,
{
    mesh.x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style((FONT, size * k))
        .axis_desc_style((FONT, desc_size * k))
        .light_line_style(GRID_LIGHT)
        .bold_line_style(GRID_BOLD)
}

/// The title block: `pieces` in a line (as many as fit), each in its colour, and `subtitle`.
fn draw_title<DB: DrawingBackend>(
    area: &Area<DB>,
    pieces: &[(String, RGBColor)],
    subtitle: &str,
    k: u32,
) -> Drawn<DB> {
    let ki = k as i32;
    let big = TextStyle::from((FONT, 26 * k).into_font()).color(&INK);
    let small = TextStyle::from((FONT, 15 * k).into_font()).color(&TARGET_INK);
    let mut x = 24 * ki;
    let width = area.dim_in_pixel().0 as i32;
    for (text, colour) in pieces {
        let (w, _) = area.estimate_text_size(text, &big)?;
        if x + w as i32 > width - 10 * ki {
            break;
        }
        area.draw_text(text, &big.color(colour), (x, 14 * ki))?;
        x += w as i32;
    }
    area.draw_text(subtitle, &small, (24 * ki, 50 * ki))?;
    Ok(())
}

impl Drawing for Figure {
    fn size(&self) -> (u32, u32) {
        let bank = if bank::any(self) { BANK_H } else { 0 };
        (WIDTH, TITLE_H + world_box(&self.bounds).2 + BOTTOM_H + bank)
    }

    /// The scenario's name and each vehicle's verdicts, each piece with its colour.
    fn title(&self) -> (Vec<(String, RGBColor)>, String) {
        let verdict = |o: &str, pass: bool| {
            let (word, colour) = if pass { ("PASS", PASS) } else { ("FAIL", FAIL) };
            (format!("{o} {word}"), colour)
        };
        let mut pieces = vec![(self.title.clone(), INK)];
        for (i, v) in self.vehicles.iter().enumerate() {
            let sep = if i == 0 { "   —   " } else { ";   " };
            pieces.push((format!("{sep}{}: ", v.name), INK));
            pieces.push(verdict("O1", v.o1));
            pieces.push((", ".to_string(), INK));
            pieces.push(verdict("O2", v.o2));
        }
        (pieces, self.subtitle.clone())
    }

    /// The world panel over the φ panel (over the bank panel of fixed-wing runs), each with
    /// its legend.
    fn draw<DB: DrawingBackend>(&self, charts: &Area<DB>, legend: &Area<DB>, k: u32) -> Drawn<DB> {
        let top_h = world_box(&self.bounds).2;
        let (top, bottom) = charts.split_vertically(top_h * k);
        let (top_legend, bottom_legend) = legend.split_vertically(top_h * k);
        world::draw_world(self, &top, k)?;
        draw_legend(&top_legend, &world::world_legend(self), k)?;
        let (phi_area, bank_area) = bottom.split_vertically(BOTTOM_H * k);
        let (phi_legend, bank_legend) = bottom_legend.split_vertically(BOTTOM_H * k);
        phi::draw_phi(self, &phi_area, k)?;
        draw_legend(&phi_legend, &phi::phi_legend(self), k)?;
        if bank::any(self) {
            bank::draw_bank(self, &bank_area, k)?;
            draw_legend(&bank_legend, &bank::bank_legend(self), k)?;
        }
        Ok(())
    }
}

/// The least and the greatest of `values` (`None` when there are none).
fn span(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values.into_iter().fold(None, |span, v| {
        let (lo, hi) = span.unwrap_or((v, v));
        Some((lo.min(v), hi.max(v)))
    })
}

/// A tick label: no trailing zeros (`20`, `2.5`, `-0.25`). By reference: plotters' formatter.
#[allow(clippy::trivially_copy_pass_by_ref)]
fn tick(v: &f64) -> String {
    if v.abs() < 1e-9 {
        return "0".into();
    }
    let s = format!("{v:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use gvf_sim::Scenario;
    use std::path::{Path, PathBuf};

    fn shipped(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios")
            .join(name)
    }

    /// The figure of paper case 2 (a moving target) with a second vehicle and a moving obstacle.
    fn case2_and_more() -> Figure {
        let base = std::fs::read_to_string(shipped("paper-case2-moving-circle.toml")).unwrap();
        let more = r#"
[[vehicles]]
name = "b"
position = [-15.0, -8.0]
heading = 0.0
speed = 1.2
[[obstacles]]
center = [-6.0, -6.0]
velocity = [0.1, 0.0]
reactive_radius = 3.0
repulsive_radius = 1.0
"#;
        let s = Scenario::from_toml(&(base + more)).unwrap();
        Figure::new(&s, &gvf_sim::run(&s))
    }

    #[test]
    fn format_from_extension() {
        assert_eq!(Format::parse(Path::new("a/b.SVG")), Ok(Format::Svg));
        assert_eq!(Format::parse(Path::new("b.png")), Ok(Format::Png));
        let e = Format::parse(Path::new("b.jpg")).unwrap_err();
        assert!(e.starts_with("--plot b.jpg:"), "{e}");
        assert!(Format::parse(Path::new("b")).is_err());
    }

    #[test]
    fn draws_svg_and_png() {
        let fig = case2_and_more();
        let text = String::from_utf8(render(&fig, Format::Svg).unwrap()).unwrap();
        assert!(text.starts_with("<svg"), "{}", &text[..text.len().min(80)]);
        assert!(text.contains("<polyline") || text.contains("<path"));
        assert!(text.contains("paper-case2-moving-circle"));
        assert!(text.contains("O1 PASS") || text.contains("O1 FAIL"));
        assert!(text.contains("b trajectory") && text.contains("moving obstacles at t = "));
        assert!(
            !text.contains("hybrid mode switch"),
            "no switch, no legend entry"
        );

        let png_bytes = render(&fig, Format::Png).unwrap();
        let decoder = png::Decoder::new(png_bytes.as_slice());
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), fig.size());
        assert_eq!(info.width, WIDTH);
        // Not blank: some pixels are neither white nor one colour.
        let px = &buf[..info.buffer_size()];
        let non_white = px.chunks(3).filter(|c| c != &[255, 255, 255]).count();
        assert!(non_white > 10_000, "{non_white} non-white pixels");
    }

    #[test]
    fn hybrid_switches_are_marked() {
        let s = Scenario::from_path(&shipped("hybrid-case1.toml")).unwrap();
        let r = gvf_sim::run(&s);
        let n = r.report.vehicles[0].metrics.switch_times_s.len();
        assert!(n > 0);
        let text = String::from_utf8(render(&Figure::new(&s, &r), Format::Svg).unwrap()).unwrap();
        assert!(text.contains("hybrid mode switch"));
        // A white square per switch, and one in the legend.
        let squares = text.matches(r##"width="8" height="8" opacity="1" fill="#FFFFFF""##);
        assert_eq!(squares.count(), n + 1);
    }

    #[test]
    fn a_fixed_wing_run_has_a_bank_panel_and_a_unicycle_run_none() {
        let case2 = std::fs::read_to_string(shipped("paper-case2-moving-circle.toml")).unwrap();
        let plane = case2.replace(
            "speed = 1.0",
            "speed = 1.0\nmodel = \"fixed-wing\"\nmax_bank = 0.1\nguidance_rate = 10.0",
        );
        let s = Scenario::from_toml(&plane).unwrap();
        let fig = Figure::new(&s, &gvf_sim::run(&s));
        assert!(bank::any(&fig));
        let su = Scenario::from_toml(&case2).unwrap();
        let uni = Figure::new(&su, &gvf_sim::run(&su));
        assert_eq!(fig.size().1, uni.size().1 + BANK_H);
        let text = String::from_utf8(render(&fig, Format::Svg).unwrap()).unwrap();
        assert!(text.contains("bank (°)") && text.contains("uav1 bank command φ_c"));
        let text = String::from_utf8(render(&case2_and_more(), Format::Svg).unwrap()).unwrap();
        assert!(!text.contains("bank (°)"));
    }
}
