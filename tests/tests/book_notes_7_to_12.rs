//! What the book's pages say about chapters 7 to 12, measured: each figure a page quotes is
//! computed here, by the test the page cites, so a change that moves it fails.

use common::book::background::background;
use common::book::diffuse::Diffuse;
use common::book::image::{Gamma, to_byte};
use common::book::material::refract;
use common::book::random::pixel_rng;
use common::museum::bug::Bug;
use common::{Camera, Hittable, Point3, Ray, Sphere, Vec3};
use weekend_tests::stats::Moments;

/// The share of full brightness a screen shows for byte `b`: the power 2.2 and the sRGB curve.
fn displayed(b: u8) -> (f64, f64) {
    let x = f64::from(b) / 255.0;
    let srgb = if x <= 0.04045 {
        x / 12.92
    } else {
        ((x + 0.055) / 1.055).powf(2.4)
    };
    (x.powf(2.2), srgb)
}

#[test]
fn a_linear_half_displays_at_about_a_fifth_and_gamma_2_restores_it() {
    let raw = to_byte(Gamma::Linear.encode(0.5));
    let encoded = to_byte(Gamma::Two.encode(0.5));
    assert_eq!((raw, encoded), (127, 181));
    let (power, srgb) = displayed(raw);
    assert_eq!(format!("{power:.2} {srgb:.2}"), "0.22 0.21");
    let (power, srgb) = displayed(encoded);
    assert_eq!(format!("{power:.2} {srgb:.2}"), "0.47 0.46");
}

#[test]
fn the_in_ball_bounce_sees_a_bluer_sky_above_an_open_surface() {
    // A surface facing up under the open sky sees the sky's colour in the bounce direction. The
    // sky is (1 − t/2, 1 − 3t/10, 1) with t = (1 + cos θ)/2: its blue is 1 in every direction,
    // its red and green fall towards the zenith. The in-ball lobe's E[cos θ] is 4/5 against
    // Lambert's 2/3, so it sees less red (by 1/4 · 2/15 = 1/30) and less green (3/20 · 2/15 =
    // 1/50), and exactly the same blue: a bias in the ratio 5 : 3 : 0.
    let up = Vec3::new(0.0, 1.0, 0.0);
    let sky = |diffuse: Diffuse, stream| {
        let mut rng = pixel_rng(0x5CE, stream);
        let (mut r, mut g) = (Moments::default(), Moments::default());
        for _ in 0..200_000 {
            let c = background(&Ray::new(Vec3::ZERO, diffuse.direction(up, &mut rng)));
            assert!((c.z - 1.0).abs() < 1e-15, "the sky's blue is {}", c.z);
            r.push(c.x);
            g.push(c.y);
        }
        (r, g)
    };
    let (ball_r, ball_g) = sky(Diffuse::InBall, 1);
    let (lamb_r, lamb_g) = sky(Diffuse::Lambertian, 2);
    for (ball, lamb, expected) in [
        (&ball_r, &lamb_r, -1.0 / 30.0),
        (&ball_g, &lamb_g, -1.0 / 50.0),
    ] {
        let d = ball.mean() - lamb.mean();
        let se = ball.standard_error().hypot(lamb.standard_error());
        eprintln!("in-ball − Lambert: {d:+.5} ± {se:.5} (expected {expected:+.5})");
        assert!((d - expected).abs() < 5.0 * se, "{d} against {expected}");
    }
}

/// Where the ray from the origin through (x, y, −1) stops hitting `world`, bisected between a
/// hit at `inside` and a miss at `outside` along the segment between them.
fn edge(world: &impl Hittable, inside: (f64, f64), outside: (f64, f64)) -> (f64, f64) {
    let hits = |(x, y): (f64, f64)| {
        world
            .hit(
                &Ray::new(Vec3::ZERO, Vec3::new(x, y, -1.0)),
                0.0,
                f64::INFINITY,
            )
            .is_some()
    };
    assert!(hits(inside) && !hits(outside));
    let (mut a, mut b) = (inside, outside);
    for _ in 0..60 {
        let m = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
        if hits(m) { a = m } else { b = m }
    }
    a
}

#[test]
fn at_90_degrees_the_fov_spheres_touch_top_and_bottom_and_run_off_the_sides() {
    let camera = ch10_camera::camera(ch10_camera::Scene::Fov, 2.0);
    let world = ch10_camera::fov_world();
    // The image rectangle on the plane z = −1 spans x in ±2 and y in ±1.
    assert!((camera.horizontal.x - 4.0).abs() < 1e-12 && (camera.vertical.y - 2.0).abs() < 1e-12);
    // The silhouette's highest point, over a fine sweep of x: a radius-R sphere at (R, 0, −1)
    // reaches y = R/√(1 − R²), which is 1 for R = cos(π/4): it just touches the top edge.
    let top = (1..2800)
        .map(|k| {
            edge(
                &world,
                (f64::from(k) * 1e-3, 0.0),
                (f64::from(k) * 1e-3, 3.0),
            )
            .1
        })
        .fold(0.0, f64::max);
    // The outer edge along y = 0 is at 2R/(1 − R²) = 2√2, beyond the side edge at 2.
    let side = edge(&world, (1.0, 0.0), (4.0, 0.0)).0;
    let left = edge(&world, (-1.0, 0.0), (-4.0, 0.0)).0;
    eprintln!("silhouette: top y = {top:.7}, sides x = {left:.4} and {side:.4}");
    assert!((top - 1.0).abs() < 1e-6, "top {top}");
    assert_eq!(format!("{side:.2} {left:.2}"), "2.83 -2.83");
    // The vertical angle is 90°; across, a 2 : 1 picture sees 2·atan 2.
    let (left, right) = (
        camera.get_ray(0.0, 0.5).direction,
        camera.get_ray(1.0, 0.5).direction,
    );
    let across = (left.dot(right) / (left.length() * right.length()))
        .acos()
        .to_degrees();
    assert_eq!(format!("{across:.0}"), "127");
    // So the rays through the middle of the left and right edges of the picture hit spheres.
    for s in [0.0, 1.0] {
        let ray = camera.get_ray(s, 0.5);
        assert!(world.hit(&ray, 0.0, f64::INFINITY).is_some());
    }
}

/// The depth of `p` in front of `camera`, along its viewing axis.
fn depth(camera: &Camera, p: Point3) -> f64 {
    let centre = camera.lower_left_corner + 0.5 * camera.horizontal + 0.5 * camera.vertical;
    let axis = (centre - camera.origin).normalize();
    (p - camera.origin).dot(axis)
}

/// The radius in pixels of the disc over which a thin-lens `camera` spreads the point `p`, for an
/// image `rows` pixels high: a ray from the lens's rim through `p` meets the plane of focus
/// that far from the pinhole ray through `p`.
fn blur_pixels(camera: &Camera, p: Point3, rows: u32) -> f64 {
    let focus = depth(
        camera,
        camera.lower_left_corner + 0.5 * camera.horizontal + 0.5 * camera.vertical,
    );
    let on_plane = |from: Point3| {
        let d = p - from;
        let axis_step = depth(camera, p) - depth(camera, from);
        from + d * ((focus - depth(camera, from)) / axis_step)
    };
    let rim = camera.origin + camera.lens_radius * camera.u;
    let miss = (on_plane(rim) - on_plane(camera.origin)).length();
    miss / (camera.vertical.length() / f64::from(rows))
}

#[test]
fn the_cover_is_focused_ten_units_away_not_on_lookat() {
    let (nx, ny) = ch12_cover::SIZE;
    let camera = ch12_cover::camera(f64::from(nx) / f64::from(ny));
    let lookat = Point3::ZERO;
    let centre = camera.lower_left_corner + 0.5 * camera.horizontal + 0.5 * camera.vertical;
    let focus = depth(&camera, centre);
    let lookat_distance = (camera.origin - lookat).length();
    assert!((focus - 10.0).abs() < 1e-12 && (lookat_distance - 182f64.sqrt()).abs() < 1e-12);
    let at = |p| format!("{:.2}", depth(&camera, p));
    // The plane of focus passes through the metal sphere (radius 1), half a unit behind its
    // centre; the glass sphere's centre and lookat lie 3.3 and 3.5 units behind it.
    let metal = Point3::new(4.0, 1.0, 0.0);
    let glass = Point3::new(0.0, 1.0, 0.0);
    let brown = Point3::new(-4.0, 1.0, 0.0);
    assert_eq!(
        [at(metal), at(glass), at(lookat), at(brown)],
        ["9.49", "13.34", "13.49", "17.20"]
    );
    let from_plane = |p| format!("{:.1}", (depth(&camera, p) - focus).abs());
    assert_eq!(
        [from_plane(metal), from_plane(glass), from_plane(lookat)],
        ["0.5", "3.3", "3.5"]
    );
    // At the book's 1200 × 800 their blur discs have these radii in pixels.
    let px = |p| format!("{:.1}", blur_pixels(&camera, p, ny));
    assert_eq!(
        [px(metal), px(glass), px(lookat), px(brown)],
        ["0.6", "2.8", "2.9", "4.7"]
    );
    // A point on the plane of focus does not blur: a check of blur_pixels itself.
    assert!(blur_pixels(&camera, centre, ny) < 1e-9);
}

#[test]
fn defocus_from_the_centre_smears_every_depth_alike() {
    let (nx, ny) = (200u32, 100u32);
    let camera = ch11_defocus::camera(f64::from(nx) / f64::from(ny));
    let focus = (Point3::new(3.0, 3.0, 2.0) - Point3::new(0.0, 0.0, -1.0)).length();
    assert!((camera.lens_radius - 1.0).abs() < 1e-12);
    let pixel = camera.vertical.length() / f64::from(ny);
    assert!((camera.horizontal.length() / f64::from(nx) - pixel).abs() < 1e-12);
    // A lens offset of up to the lens radius, 1, on the plane of focus at √27 ≈ 5.196.
    let limit_px = camera.lens_radius / pixel;
    let limit_deg = (camera.lens_radius / focus).atan().to_degrees();
    assert_eq!(format!("{limit_px:.1} {limit_deg:.1}"), "54.6 10.9");
    let bug = Bug::DefocusFromCentre.shown();
    let mut rng = pixel_rng(0xDEF, 0);
    let mut widest_px: f64 = 0.0;
    let image_point = |p: Point3| {
        // Where the pinhole ray from the camera's centre through p crosses the image rectangle,
        // in pixels from its lower-left corner.
        let d = p - camera.origin;
        let plane = camera.origin + d * (focus / depth(&camera, p));
        let q = plane - camera.lower_left_corner;
        (
            q.dot(camera.horizontal) / camera.horizontal.length_squared() * f64::from(nx),
            q.dot(camera.vertical) / camera.vertical.length_squared() * f64::from(ny),
        )
    };
    for k in 0..20_000 {
        let (s, t) = (f64::from(k % 200) / 200.0, f64::from(k / 200) / 100.0);
        let ray = bug.camera_ray(&camera, s, t, &mut rng);
        assert_eq!(
            ray.origin, camera.origin,
            "the mistake starts every ray at the centre"
        );
        // It is a pinhole ray, so its points at every depth show at one image point.
        let (near, far) = (image_point(ray.at(0.1)), image_point(ray.at(10.0)));
        assert!((near.0 - far.0).abs() < 1e-9 && (near.1 - far.1).abs() < 1e-9);
        let shift = (near.0 - s * f64::from(nx)).hypot(near.1 - t * f64::from(ny));
        widest_px = widest_px.max(shift);
    }
    // Seen from the centre of the view, the same smear is an angle.
    let axis = camera.get_ray(0.5, 0.5).direction;
    let widest_deg = (0..2000)
        .map(|_| {
            let d = bug.camera_ray(&camera, 0.5, 0.5, &mut rng).direction;
            let cos = d.dot(axis) / (d.length() * axis.length());
            cos.min(1.0).acos().to_degrees()
        })
        .fold(0.0, f64::max);
    eprintln!("defocus from centre: smear up to {widest_px:.2} px, {widest_deg:.2}° at the centre");
    assert!(widest_px <= limit_px + 1e-9 && widest_px > 0.99 * limit_px);
    assert!(widest_deg <= limit_deg + 1e-9 && widest_deg > 0.99 * limit_deg);
}

/// The ray that refracts into the glass sphere `ball` and out again, as the chapter's glass does
/// whenever it can refract: None if it misses or is totally reflected inside.
fn through_glass(ball: &Sphere, ray: Ray) -> Option<Ray> {
    let n = 1.5;
    let enter = ball.hit(&ray, 1e-9, f64::INFINITY)?;
    let inside = Ray::new(enter.p, refract(ray.direction, enter.normal, 1.0 / n)?);
    let leave = ball.hit(&inside, 1e-9, f64::INFINITY)?;
    Some(Ray::new(
        leave.p,
        refract(inside.direction, -leave.normal, n)?,
    ))
}

#[test]
fn a_glass_ball_shows_the_world_upside_down() {
    // The book's test for its glass: the world seen through a glass ball is flipped, and the ray
    // through the middle of the image, printed, goes straight through the ball.
    let ball = Sphere::new(Point3::new(0.0, 0.0, -1.0), 0.5);
    let centre = through_glass(&ball, Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0)))
        .expect("the centre ray passes");
    assert!(centre.direction.normalize().dot(Vec3::new(0.0, 0.0, -1.0)) > 1.0 - 1e-12);
    assert!(
        (centre.origin.z + 1.5).abs() < 1e-12,
        "it leaves the back at z = −1.5"
    );
    // Rays through the upper half of the ball leave heading down, and the lower half up.
    for k in 1..10 {
        let y = 0.05 * f64::from(k);
        for sign in [1.0, -1.0] {
            let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, sign * y, -1.0));
            let out = through_glass(&ball, ray).expect("passes");
            assert!(sign * out.direction.y < 0.0, "at y = {}: {out:?}", sign * y);
        }
    }
}
