//! `cargo run --release -p weekend-bench --features chart --bin chart [-- --quick] [--out DIR]`:
//! speed against accuracy. For chapter 7's diffuse scene, chapter 9's glass and a small cover,
//! renders sweeps of 1 to 1024 samples per pixel with each method, measures wall time and RMSE
//! (linear colour) against a converged reference rendered with the exact methods, and writes
//! `accuracy.csv`, `accuracy.{png,svg}` (error against time) and `scaling.{csv,png,svg}` (time
//! per ray against sphere count, list against BVH). References are cached in target/weekend-bench/.

use ch12_cover::Accel;
use common::book::image::Image;
use common::plumbing::cli::SamplerArg;
use common::plumbing::render::RenderSettings;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::error::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use weekend_bench::cache;
use weekend_bench::measure::{log_log_slope, machine, rmse};
use weekend_bench::scenes::{Methods, Scene};

/// Draws `chart(root, args..)` to NAME.svg and NAME.png in `out` (plotters' PNG encoder is left
/// out, as it pulls in a second `image`: the buffer is encoded here).
macro_rules! draw_both {
    ($out:expr, $name:expr, $size:expr, $chart:ident($($arg:expr),*)) => {{
        let (out, name, size): (&Path, &str, (u32, u32)) = ($out, $name, $size);
        {
            let svg = out.join(format!("{name}.svg"));
            let root = SVGBackend::new(&svg, size).into_drawing_area();
            $chart(&root, $($arg),*)?;
            root.present()?;
        }
        let mut buf = vec![0u8; (size.0 * size.1 * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
            $chart(&root, $($arg),*)?;
            root.present()?;
        }
        let png = out.join(format!("{name}.png"));
        image::save_buffer(png, &buf, size.0, size.1, image::ColorType::Rgb8)?;
    }};
}

/// The seed of every swept render.
const SEED: u64 = 1;
/// The seed of the references: independent of the sweeps' noise.
const REF_SEED: u64 = 1_000_003;
/// Slopes are fitted from this many samples up: below it fixed costs blur the time axis.
const FIT_FROM: u32 = 16;

/// One method's sweep over one scene.
struct Series {
    scene: Scene,
    label: &'static str,
    methods: Methods,
    /// Where the pixel's and the lens's points fall (`--sampler`).
    sampler: SamplerArg,
    threads: usize,
    accel: Accel,
    /// Known to converge to something other than the reference: no slope is fitted.
    biased: bool,
}

/// One render of a sweep.
struct Point {
    spp: u32,
    seconds: f64,
    rays: u64,
    rmse: f64,
}

/// Each scene's size and reference sample count.
fn setup(scene: Scene, quick: bool) -> (u32, u32, u32) {
    let (w, h, spp) = match scene {
        Scene::Cover { .. } => (48, 32, 16_384),
        _ => (40, 20, 65_536),
    };
    (w, h, if quick { 2048 } else { spp })
}

fn series() -> Vec<Series> {
    let exact = Methods::EXACT;
    let book_diffuse = Methods {
        diffuse: common::book::diffuse::Diffuse::InBall,
        ..exact
    };
    let book_glass = Methods {
        reflectance: common::book::material::Reflectance::SchlickBook,
        ..exact
    };
    // Schlick's approximation itself, with the cosine it wants for rays leaving glass (the
    // air-side angle): charted apart from the book's cosine, so the two errors are told apart.
    let schlick = Methods {
        reflectance: common::book::material::Reflectance::SchlickOutside,
        ..exact
    };
    let cover = Scene::Cover { grid: 22 };
    let s = |scene, label, methods, sampler, threads, accel, biased| Series {
        scene,
        label,
        methods,
        sampler,
        threads,
        accel,
        biased,
    };
    use Accel::{Bvh, List};
    use SamplerArg::{Random, Sobol, Stratified};
    vec![
        s(
            Scene::Diffuse,
            "exact Lambertian",
            exact,
            Random,
            0,
            List,
            false,
        ),
        s(
            Scene::Diffuse,
            "in-ball (book)",
            book_diffuse,
            Random,
            0,
            List,
            true,
        ),
        s(
            Scene::Diffuse,
            "exact, stratified",
            exact,
            Stratified,
            0,
            List,
            false,
        ),
        s(
            Scene::Diffuse,
            "exact, 1 thread",
            exact,
            Random,
            1,
            List,
            false,
        ),
        s(
            Scene::Dielectric,
            "exact Fresnel",
            exact,
            Random,
            0,
            List,
            false,
        ),
        s(
            Scene::Dielectric,
            "Schlick, book's cosine (book)",
            book_glass,
            Random,
            0,
            List,
            true,
        ),
        s(
            Scene::Dielectric,
            "Schlick, air-side cosine",
            schlick,
            Random,
            0,
            List,
            true,
        ),
        s(
            Scene::Dielectric,
            "exact, stratified",
            exact,
            Stratified,
            0,
            List,
            false,
        ),
        s(cover, "exact, BVH", exact, Random, 0, Bvh, false),
        s(cover, "exact, list", exact, Random, 0, List, false),
        s(
            cover,
            "book methods, BVH",
            Methods::BOOK,
            Random,
            0,
            Bvh,
            true,
        ),
        s(cover, "exact, BVH, 1 thread", exact, Random, 1, Bvh, false),
        s(
            cover,
            "exact, BVH, stratified",
            exact,
            Stratified,
            0,
            Bvh,
            false,
        ),
        s(cover, "exact, BVH, Sobol", exact, Sobol, 0, Bvh, false),
    ]
}

/// The converged image of `scene` with the exact methods, from the cache or rendered now.
fn reference(scene: Scene, quick: bool) -> Result<Image, Box<dyn Error>> {
    let (w, h, spp) = setup(scene, quick);
    let name = format!("ref-{}-{w}x{h}-{spp}spp-seed{REF_SEED}.f64", scene.name());
    Ok(cache::cached(&name, w, h, || {
        eprintln!(
            "rendering the {} reference: {w}x{h}, {spp} spp ...",
            scene.name()
        );
        let settings = RenderSettings::new(w, h).jittered(spp).seed(REF_SEED);
        let r = scene.render(Methods::EXACT, Accel::Bvh, &settings);
        eprintln!("  {:.1} s", r.stats.elapsed.as_secs_f64());
        r.image
    }))
}

/// The sweep of one series: the fastest of a few repeats at small counts, where noise is large.
fn sweep(s: &Series, reference: &Image, counts: &[u32], quick: bool) -> Vec<Point> {
    let (w, h, _) = setup(s.scene, quick);
    counts
        .iter()
        .map(|&spp| {
            let mut settings = RenderSettings::new(w, h).seed(SEED).threads(s.threads);
            settings.sampling = s.sampler.sampling(spp);
            // The fastest of a few runs: the machine is shared, and load only ever adds time.
            let repeats = if spp <= 128 {
                3
            } else if spp <= 512 {
                2
            } else {
                1
            };
            let runs: Vec<_> = (0..repeats)
                .map(|_| s.scene.render(s.methods, s.accel, &settings))
                .collect();
            let seconds = runs
                .iter()
                .map(|r| r.stats.elapsed.as_secs_f64())
                .fold(f64::INFINITY, f64::min);
            Point {
                spp,
                seconds,
                rays: runs[0].stats.rays,
                rmse: rmse(&runs[0].image, reference),
            }
        })
        .collect()
}

/// The fitted log-log slopes of RMSE against wall time and against samples per pixel.
fn fitted_slopes(points: &[Point]) -> (f64, f64) {
    let fit = |x: &dyn Fn(&Point) -> f64| {
        let v: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.spp >= FIT_FROM)
            .map(|p| (x(p), p.rmse))
            .collect();
        log_log_slope(&v)
    };
    (fit(&|p| p.seconds), fit(&|p| f64::from(p.spp)))
}

fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let quick = args.iter().any(|a| a == "--quick");
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1))
        .map_or_else(|| PathBuf::from("bench/charts"), PathBuf::from);
    std::fs::create_dir_all(&out)?;
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| "the DejaVu font did not load")?;
    let max = if quick { 64 } else { 1024 };
    let counts: Vec<u32> = (0..).map(|k| 1u32 << k).take_while(|&n| n <= max).collect();
    let machine = machine();

    let mut results = Vec::new();
    let mut csv = String::from("scene,series,spp,threads,accel,seconds,rays,rmse\n");
    let mut slopes = String::from("scene,series,biased,slope_vs_time,slope_vs_spp\n");
    for s in series() {
        let reference = reference(s.scene, quick)?;
        let points = sweep(&s, &reference, &counts, quick);
        let (slope, slope_spp) = fitted_slopes(&points);
        eprintln!(
            "{:<12} {:<22} slope {slope:+.3} (against spp {slope_spp:+.3}){}  ({} spp: {:.4} s, RMSE {:.5})",
            s.scene.name(),
            s.label,
            if s.biased { " (biased)" } else { "" },
            max,
            points.last().map_or(0.0, |p| p.seconds),
            points.last().map_or(0.0, |p| p.rmse),
        );
        for p in &points {
            writeln!(
                csv,
                "{},\"{}\",{},{},{:?},{:.6},{},{:.6e}",
                s.scene.name(),
                s.label,
                p.spp,
                s.threads,
                s.accel,
                p.seconds,
                p.rays,
                p.rmse
            )?;
        }
        writeln!(
            slopes,
            "{},\"{}\",{},{slope:.4},{slope_spp:.4}",
            s.scene.name(),
            s.label,
            s.biased
        )?;
        results.push((s, points, (slope, slope_spp)));
    }
    std::fs::write(out.join("accuracy.csv"), csv)?;
    std::fs::write(out.join("slopes.csv"), slopes)?;
    let note = format!(
        "{machine}; sweep seed {SEED}, reference seed {REF_SEED}; {}..{max} spp; \
         references: exact methods, {} spp (diffuse, glass 40x20) and {} spp (cover 48x32); \
         slopes fitted from {FIT_FROM} spp",
        counts[0],
        setup(Scene::Diffuse, quick).2,
        setup(Scene::Cover { grid: 22 }, quick).2,
    );
    draw_both!(
        &out,
        "accuracy",
        (1500, 600),
        accuracy_chart(&results, &note)
    );

    let scaling = scaling(quick);
    let mut csv = String::from("grid,spheres,accel,seconds,rays,ns_per_ray\n");
    for (grid, spheres, accel, seconds, rays) in &scaling {
        let ns = seconds / *rays as f64 * 1e9;
        writeln!(
            csv,
            "{grid},{spheres},{accel:?},{seconds:.6},{rays},{ns:.2}"
        )?;
    }
    std::fs::write(out.join("scaling.csv"), csv)?;
    let note = format!(
        "{machine}; cover layout of the book's program, 48x32, 4 spp, seed {SEED}, all threads"
    );
    draw_both!(&out, "scaling", (900, 560), scaling_chart(&scaling, &note));
    eprintln!("wrote {}", out.display());
    Ok(())
}

/// Renders the cover at every grid size with both accelerations: (grid, spheres, accel,
/// seconds, rays); the fastest of three runs, the two interleaved so load hits both alike.
fn scaling(quick: bool) -> Vec<(i32, usize, Accel, f64, u64)> {
    let grids: &[i32] = if quick {
        &[4, 22, 70]
    } else {
        &[4, 8, 16, 22, 32, 45, 70, 100]
    };
    let settings = RenderSettings::new(48, 32).jittered(4).seed(SEED);
    let mut rows = Vec::new();
    for &grid in grids {
        let scene = Scene::Cover { grid };
        let spheres = scene.world(Methods::BOOK).objects.len();
        let mut best = [(f64::INFINITY, 0u64); 2];
        for _ in 0..3 {
            for (k, accel) in [Accel::List, Accel::Bvh].into_iter().enumerate() {
                let r = scene.render(Methods::BOOK, accel, &settings);
                best[k].0 = best[k].0.min(r.stats.elapsed.as_secs_f64());
                best[k].1 = r.stats.rays;
            }
        }
        for (k, accel) in [Accel::List, Accel::Bvh].into_iter().enumerate() {
            let (seconds, rays) = best[k];
            eprintln!(
                "grid {grid:>3} ({spheres:>5} spheres) {accel:?}: {seconds:.4} s, {rays} rays, {:.1} ns/ray",
                seconds / rays as f64 * 1e9
            );
            rows.push((grid, spheres, accel, seconds, rays));
        }
    }
    rows
}

type Results = Vec<(Series, Vec<Point>, (f64, f64))>;

/// Log-log RMSE against wall time, one panel per scene.
fn accuracy_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    results: &Results,
    note: &str,
) -> Result<(), Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (top, rest) = root.split_vertically(56);
    top.draw_text(
        "Speed against accuracy: RMSE (linear colour) against wall time, log-log",
        &("sans-serif", 20).into_text_style(&top),
        (12, 6),
    )?;
    top.draw_text(note, &("sans-serif", 13).into_text_style(&top), (12, 32))?;
    let scenes = ["diffuse", "dielectric", "cover-grid22"];
    let titles = [
        "chapter 7: diffuse, 40x20",
        "chapter 9: glass, 40x20",
        "chapter 12: cover, 48x32",
    ];
    for (panel, (scene, title)) in rest
        .split_evenly((1, 3))
        .iter()
        .zip(scenes.iter().zip(titles))
    {
        let mine: Vec<_> = results
            .iter()
            .filter(|(s, _, _)| s.scene.name() == *scene)
            .collect();
        let all = mine.iter().flat_map(|(_, p, _)| p.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64);
        for p in all {
            x0 = x0.min(p.seconds);
            x1 = x1.max(p.seconds);
            y0 = y0.min(p.rmse);
            y1 = y1.max(p.rmse);
        }
        let mut chart = ChartBuilder::on(panel)
            .caption(title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(
                (x0 / 1.5..x1 * 1.5).log_scale(),
                (y0 / 1.5..y1 * 1.5).log_scale(),
            )?;
        chart
            .configure_mesh()
            .x_desc("wall time (s)")
            .y_desc("RMSE")
            .x_label_formatter(&|x| format!("{x:.0e}"))
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()?;
        for (i, (s, points, (slope, slope_spp))) in mine.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            let label = if s.biased {
                format!("{} (biased)", s.label)
            } else {
                format!("{}: slope {slope:+.2} (vs spp {slope_spp:+.2})", s.label)
            };
            let line: Vec<(f64, f64)> = points.iter().map(|p| (p.seconds, p.rmse)).collect();
            chart
                .draw_series(LineSeries::new(line.clone(), color.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                });
            chart.draw_series(line.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
        }
        // The reference slope, through the first series' point at FIT_FROM samples.
        if let Some(p) = mine
            .first()
            .and_then(|(_, ps, _)| ps.iter().find(|p| p.spp == FIT_FROM))
        {
            let at = |x: f64| p.rmse * (x / p.seconds).powf(-0.5);
            chart
                .draw_series(LineSeries::new(
                    [(x0, at(x0)), (x1, at(x1))],
                    BLACK.stroke_width(1),
                ))?
                .label("slope -1/2")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .label_font(("sans-serif", 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}

/// Log-log time per ray against sphere count, list against BVH.
fn scaling_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    rows: &[(i32, usize, Accel, f64, u64)],
    note: &str,
) -> Result<(), Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (top, rest) = root.split_vertically(50);
    top.draw_text(
        "Wall time per ray against sphere count",
        &("sans-serif", 20).into_text_style(&top),
        (12, 6),
    )?;
    top.draw_text(note, &("sans-serif", 12).into_text_style(&top), (12, 30))?;
    let ns = |r: &(i32, usize, Accel, f64, u64)| r.3 / r.4 as f64 * 1e9;
    let (n0, n1) = rows.iter().fold((f64::INFINITY, 0.0f64), |(a, b), r| {
        (a.min(r.1 as f64), b.max(r.1 as f64))
    });
    let (t0, t1) = rows.iter().fold((f64::INFINITY, 0.0f64), |(a, b), r| {
        (a.min(ns(r)), b.max(ns(r)))
    });
    let mut chart = ChartBuilder::on(&rest)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (n0 / 1.3..n1 * 1.3).log_scale(),
            (t0 / 1.5..t1 * 1.5).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("spheres")
        .y_desc("ns per ray (wall, all threads)")
        .draw()?;
    for (i, accel) in [Accel::List, Accel::Bvh].into_iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let line: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.2 == accel)
            .map(|r| (r.1 as f64, ns(r)))
            .collect();
        chart
            .draw_series(LineSeries::new(line.clone(), color.stroke_width(2)))?
            .label(match accel {
                Accel::List => "the book's list",
                Accel::Bvh => "BVH",
            })
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
        chart.draw_series(line.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}
