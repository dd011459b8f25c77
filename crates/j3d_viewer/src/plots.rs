//! Plots of the lighting functions for the lights and materials of the example shown: the
//! attenuation `1/(kc + kl·d + kq·d²)` of every point and spot light, the spot falloff
//! `cos(θ)^concentration` inside the cone, and the highlight lobes `cos(α)^n` for the
//! lecture's exponents 64, 8, 2, 1 next to the shininess of every material.

use crate::inspector::{lights, nodes};
use eframe::egui;
use egui_plot::{
    HoverPosition, Legend, Line, LineStyle, Plot, PlotPoint, PlotPoints, Text, VLine,
    uniform_grid_spacer,
};
use j3d_core::{LightKind, NodeRef};
use j3d_utils::universe::SimpleUniverse;

/// How many points each curve has.
const SAMPLES: usize = 200;

fn curve(range: (f64, f64), f: impl Fn(f64) -> f64) -> PlotPoints<'static> {
    (0..=SAMPLES)
        .map(|i| {
            let x = range.0 + (range.1 - range.0) * i as f64 / SAMPLES as f64;
            [x, f(x)]
        })
        .collect()
}

/// A plot of `height` points with a legend, numbered axes named with their units (`x`,
/// `x_unit`, `y`), a readout of the curve under the pointer, 0 and 1 on the y axis always in
/// view, and the wheel left to the panel's scrolling.
fn plot<'a>(id: &'a str, height: f32, x: &'a str, x_unit: &'a str, y: &'a str) -> Plot<'a> {
    // Degrees are written on the ticks; other units only in the axis name.
    let tick_unit = if x_unit == "°" { "°" } else { "" };
    // Ticks every 1, 5 and 10 units, or 5, 15 and 45 degrees.
    let steps = if x_unit == "°" {
        [5.0, 15.0, 45.0]
    } else {
        [1.0, 5.0, 10.0]
    };
    Plot::new(id)
        .height(height)
        .legend(Legend::default())
        .include_y(0.0)
        .include_y(1.0)
        .allow_scroll(false)
        .x_axis_label(format!("{x} ({x_unit})"))
        .y_axis_label(y)
        .x_grid_spacer(uniform_grid_spacer(move |_| steps))
        .x_axis_formatter(move |mark, _| format!("{}{tick_unit}", mark.value))
        .label_formatter(move |pos| {
            Some(match pos {
                HoverPosition::NearDataPoint {
                    plot_name,
                    position,
                    ..
                } => format!(
                    "{plot_name}\n{x} = {:.2} {x_unit}\n{y} = {:.3}",
                    position.x, position.y
                ),
                HoverPosition::Elsewhere { position } => {
                    format!("{x} = {:.2} {x_unit}\n{y} = {:.3}", position.x, position.y)
                }
            })
        })
}

/// Every shininess the shapes of `universe` use, with the shapes that use it (each named as
/// the k-th shape in graph order: its name, or Shape3D #k).
fn shininess_by_shape(universe: &SimpleUniverse) -> Vec<(f32, Vec<String>)> {
    let mut out: Vec<(f32, Vec<String>)> = Vec::new();
    let shapes = nodes(universe)
        .into_iter()
        .filter(|n| matches!(n.as_ref_kind(), NodeRef::Shape3D(_)));
    for (k, n) in shapes.enumerate() {
        let NodeRef::Shape3D(s) = n.as_ref_kind() else {
            continue;
        };
        let Some(m) = s.appearance_unchecked().and_then(|a| a.values().material) else {
            continue;
        };
        let shininess = m.values().shininess;
        let name = n.get_name().unwrap_or_else(|| format!("Shape3D #{k}"));
        match out.iter_mut().find(|(v, _)| *v == shininess) {
            Some((_, names)) => names.push(name),
            None => out.push((shininess, vec![name])),
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Shows the three plots for `universe`; `clamped` draws the lecture's `min(att, 1)` too.
pub fn show(ui: &mut egui::Ui, universe: &SimpleUniverse, clamped: bool) {
    let lights = lights(universe);
    ui.strong("Attenuation 1/(kc + kl·d + kq·d²) over the distance d");
    ui.weak("d from 0 to 10 units; a factor above 4 is drawn at 4");
    let positional: Vec<_> = lights
        .iter()
        .enumerate()
        .filter_map(|(i, l)| match l.values().kind {
            LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } => {
                Some((i, l.class_name(), attenuation))
            }
            _ => None,
        })
        .collect();
    if positional.is_empty() {
        ui.label("no point or spot lights in this example");
    } else {
        plot("attenuation", 160.0, "distance d", "units", "attenuation").show(ui, |p| {
            for &(i, class, a) in &positional {
                let att = move |d: f64| 1.0 / (a.x as f64 + a.y as f64 * d + a.z as f64 * d * d);
                // An unbounded factor (attenuation (0, 0, 0)) is drawn cut off at 4.
                p.line(Line::new(
                    format!("{class} {i}"),
                    curve((0.0, 10.0), move |d| att(d).min(4.0)),
                ));
                if clamped {
                    p.line(
                        Line::new(
                            format!("{class} {i}, min(att, 1)"),
                            curve((0.0, 10.0), move |d| att(d).min(1.0)),
                        )
                        .style(LineStyle::dashed_loose()),
                    );
                }
            }
        });
    }

    ui.strong("Spot falloff cos(θ)^concentration inside the cone");
    let spots: Vec<_> = lights
        .iter()
        .enumerate()
        .filter_map(|(i, l)| match l.values().kind {
            LightKind::Spot {
                spread_angle,
                concentration,
                ..
            } => Some((i, spread_angle as f64, concentration as f64)),
            _ => None,
        })
        .collect();
    if spots.is_empty() {
        ui.label("no spot lights in this example");
    } else {
        plot("spot", 160.0, "angle θ from the axis", "°", "spot factor").show(ui, |p| {
            for &(i, spread, n) in &spots {
                let f = move |deg: f64| {
                    let t = deg.to_radians();
                    if t <= spread { t.cos().powf(n) } else { 0.0 }
                };
                p.line(Line::new(
                    format!("SpotLight {i}: n = {n}"),
                    curve((0.0, 90.0), f),
                ));
                if spread < std::f64::consts::FRAC_PI_2 {
                    let deg = spread.to_degrees();
                    let name = format!("SpotLight {i}: cut-off {deg:.1}°");
                    p.vline(VLine::new(name.clone(), deg));
                    p.text(Text::new(
                        name,
                        PlotPoint::new(deg, 0.5),
                        format!("cut-off {deg:.1}°"),
                    ));
                }
            }
        });
    }

    ui.strong("Highlights cos(α)^n (α between h and n, or r and v)");
    let exponents = shininess_by_shape(universe);
    plot("lobes", 180.0, "angle α", "°", "cos(α)^n").show(ui, |p| {
        for n in [64.0, 8.0, 2.0, 1.0] {
            p.line(
                Line::new(
                    format!("lecture n = {n}"),
                    curve((-90.0, 90.0), move |a: f64| {
                        a.to_radians().cos().max(0.0).powf(n)
                    }),
                )
                .style(LineStyle::dashed_dense()),
            );
        }
        for (n, shapes) in &exponents {
            let n = *n as f64;
            p.line(
                Line::new(
                    format!("n = {n}: {}", short_list(shapes)),
                    curve((-90.0, 90.0), move |a: f64| {
                        a.to_radians().cos().max(0.0).powf(n)
                    }),
                )
                .width(2.0),
            );
        }
    });
}

/// Names for a legend: all of them, or the first two and how many more.
fn short_list(names: &[String]) -> String {
    match names {
        [] => String::new(),
        [a] => a.clone(),
        [a, b] => format!("{a}, {b}"),
        [a, b, rest @ ..] => format!("{a}, {b} and {} more", rest.len()),
    }
}
