//! Plots of the lighting functions for the lights and materials of the example shown: the
//! attenuation `1/(kc + kl·d + kq·d²)` of every point and spot light, the spot falloff
//! `cos(θ)^concentration` inside the cone, and the highlight lobes `cos(α)^n` for the
//! lecture's exponents 64, 8, 2, 1 next to the shininess of every material.

use crate::inspector::{lights, materials};
use eframe::egui;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};
use j3d_core::LightKind;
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

/// A plot of `height` points with a legend, 0 and 1 on the y axis always in view, and the
/// wheel left to the panel's scrolling.
fn plot(id: &str, height: f32) -> Plot<'_> {
    Plot::new(id)
        .height(height)
        .legend(Legend::default())
        .include_y(0.0)
        .include_y(1.0)
        .allow_scroll(false)
}

/// Shows the three plots for `universe`; `clamped` draws the lecture's `min(att, 1)` too.
pub fn show(ui: &mut egui::Ui, universe: &SimpleUniverse, clamped: bool) {
    let lights = lights(universe);
    ui.strong("Attenuation 1/(kc + kl·d + kq·d²) over the distance d (drawn up to 4)");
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
        plot("attenuation", 160.0).show(ui, |p| {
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
        plot("spot", 160.0).show(ui, |p| {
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
                    p.vline(VLine::new(format!("cut-off {i}"), spread.to_degrees()));
                }
            }
        });
    }

    ui.strong("Highlights cos(α)^n (α between h and n, or r and v)");
    let mut exponents: Vec<f32> = materials(universe)
        .iter()
        .map(|m| m.values().shininess)
        .collect();
    exponents.sort_by(f32::total_cmp);
    exponents.dedup();
    plot("lobes", 180.0).show(ui, |p| {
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
        for &n in &exponents {
            let n = n as f64;
            p.line(
                Line::new(
                    format!("material n = {n}"),
                    curve((-90.0, 90.0), move |a: f64| {
                        a.to_radians().cos().max(0.0).powf(n)
                    }),
                )
                .width(2.0),
            );
        }
    });
}
