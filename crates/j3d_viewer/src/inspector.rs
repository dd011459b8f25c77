//! The scene graph inspector: the example's graph as a tree (groups, transforms, shapes with
//! their appearances, lights with their bounds), and live editing of lights, materials and
//! textures (mode, filters, boundary modes) through the API's own setters, so their range
//! checks apply and a refusal shows its message.

use eframe::egui;
use glam::Vec3;
use j3d_core::traverse::{Children, children_of, walk_roots};
use j3d_core::{
    Bounds, DirectionalLight, Light, LightKind, Material, Node, NodeRef, PointLight, SpotLight,
    Texture, TextureAttributes,
};
use j3d_utils::universe::SimpleUniverse;

/// What the user changed in one frame of the interface.
#[derive(Default)]
pub struct Edits {
    /// Something changed: the picture must be rendered again.
    pub changed: bool,
    /// The message of a setter that refused a value.
    pub error: Option<String>,
}

impl Edits {
    /// Takes in what a setter answered.
    pub(crate) fn apply(&mut self, result: j3d_core::Result<()>) {
        match result {
            Ok(()) => self.changed = true,
            Err(e) => self.error = Some(e.to_string()),
        }
    }
}

/// Shows the graphs of `universe`'s locale, with the nodes in `reveal` (a path from a
/// branch graph down, see [`path_to`]) opened and the last one scrolled into view; returns
/// what was edited.
pub fn show(ui: &mut egui::Ui, universe: &SimpleUniverse, reveal: &[usize]) -> Edits {
    let mut edits = Edits::default();
    ui.label("Every branch graph of the Locale. Light, material and texture fields are live: changing one calls its setter.");
    for (i, root) in universe.get_locale().roots().iter().enumerate() {
        node(
            ui,
            root,
            &format!("branch graph {i}"),
            &mut edits,
            0,
            reveal,
        );
    }
    edits
}

/// How many levels of nested headers the tree shows: a display limit only (deeper headers
/// would be too narrow to read). The graph's own depth limit is j3d_core::traverse::MAX_DEPTH.
const MAX_DEPTH: usize = 64;

fn title(n: &Node) -> String {
    match n.get_name() {
        Some(name) => format!("{} \"{name}\"", n.class_name()),
        None => n.class_name().to_string(),
    }
}

fn node(
    ui: &mut egui::Ui,
    n: &Node,
    prefix: &str,
    edits: &mut Edits,
    depth: usize,
    reveal: &[usize],
) {
    if depth > MAX_DEPTH {
        ui.label("… (deeper levels not shown)");
        return;
    }
    let label = if prefix.is_empty() {
        title(n)
    } else {
        format!("{prefix}: {}", title(n))
    };
    let revealed = reveal.contains(&n.object_id());
    let header = egui::CollapsingHeader::new(label)
        .id_salt(n.object_id())
        .default_open(depth < 2)
        .open(revealed.then_some(true));
    if revealed && reveal.last() == Some(&n.object_id()) {
        ui.scroll_to_cursor(Some(egui::Align::Center));
    }
    match n.as_ref_kind() {
        NodeRef::Group(_) | NodeRef::Switch(_) | NodeRef::Link(_) => {
            header.show(ui, |ui| children(ui, n, edits, depth, reveal));
        }
        NodeRef::TransformGroup(tg) => {
            header.show(ui, |ui| {
                let m = tg.transform_unchecked().to_row_major();
                egui::Grid::new(("transform", n.object_id())).show(ui, |ui| {
                    for r in 0..3 {
                        for c in 0..4 {
                            ui.monospace(format!("{:+.3}", m[r * 4 + c]));
                        }
                        ui.end_row();
                    }
                });
                children(ui, n, edits, depth, reveal);
            });
        }
        NodeRef::Shape3D(s) => {
            header.show(ui, |ui| {
                let geometries = s.geometries_unchecked();
                let vertices: usize = geometries.iter().map(|g| g.vertex_count()).sum();
                ui.label(format!(
                    "{} geometr{} with {vertices} vertices",
                    geometries.len(),
                    if geometries.len() == 1 { "y" } else { "ies" }
                ));
                match s.appearance_unchecked() {
                    None => {
                        ui.label("no Appearance: drawn white and unlit");
                    }
                    Some(app) => {
                        let v = app.values();
                        for line in appearance_summary(&v) {
                            ui.label(line);
                        }
                        match &v.material {
                            None => {
                                ui.label("no Material: not lit");
                            }
                            Some(m) => material(ui, n.object_id(), m, edits, revealed),
                        }
                        if let Some(t) = &v.texture {
                            texture(ui, n.object_id(), t, v.texture_attributes.as_ref(), edits);
                        }
                    }
                }
            });
        }
        NodeRef::Light(l) => {
            header.show(ui, |ui| light(ui, &l, edits));
        }
        _ => {
            ui.label(label_for_leaf(n));
        }
    }
}

/// One line per node component of an appearance other than its Material.
fn appearance_summary(v: &j3d_core::AppearanceValues) -> Vec<String> {
    use j3d_core::{PolygonAttributes as P, TransparencyAttributes as T};
    let mut out = Vec::new();
    if let Some(c) = &v.coloring_attributes {
        let c = c.values();
        out.push(format!(
            "ColoringAttributes: {:?} shading, colour ({:.2}, {:.2}, {:.2})",
            c.effective_shade_model(),
            c.color.x,
            c.color.y,
            c.color.z
        ));
    }
    if let Some(t) = &v.transparency_attributes {
        let t = t.values();
        let mode = match t.mode {
            T::NONE => "NONE",
            T::FASTEST => "FASTEST",
            T::NICEST => "NICEST",
            T::SCREEN_DOOR => "SCREEN_DOOR",
            _ => "BLENDED",
        };
        out.push(format!(
            "TransparencyAttributes: {mode}, transparency {:.2}",
            t.transparency
        ));
    }
    if let Some(p) = &v.polygon_attributes {
        let p = p.values();
        let mode = match p.polygon_mode {
            P::POLYGON_POINT => "POLYGON_POINT",
            P::POLYGON_LINE => "POLYGON_LINE",
            _ => "POLYGON_FILL",
        };
        let cull = match p.cull_face {
            P::CULL_NONE => "CULL_NONE",
            P::CULL_FRONT => "CULL_FRONT",
            _ => "CULL_BACK",
        };
        out.push(format!("PolygonAttributes: {mode}, {cull}"));
    }
    if let Some(t) = &v.texture {
        let t = t.values();
        let kind = match t.kind {
            j3d_core::TextureKind::Texture2D => "Texture2D",
            j3d_core::TextureKind::CubeMap => "TextureCubeMap",
        };
        let generation = v.tex_coord_generation.as_ref().map(|g| {
            use j3d_core::TexCoordGeneration as G;
            match g.values().mode {
                G::EYE_LINEAR => ", TexCoordGeneration EYE_LINEAR",
                G::SPHERE_MAP => ", TexCoordGeneration SPHERE_MAP",
                G::NORMAL_MAP => ", TexCoordGeneration NORMAL_MAP",
                G::REFLECTION_MAP => ", TexCoordGeneration REFLECTION_MAP",
                _ => ", TexCoordGeneration OBJECT_LINEAR",
            }
        });
        out.push(format!(
            "{kind} {}×{}{}{}",
            t.width,
            t.height,
            if v.texture_attributes.is_some() {
                " with TextureAttributes"
            } else {
                ""
            },
            generation.unwrap_or("")
        ));
    }
    if v.bump_map.is_some() {
        out.push("BumpMap (per-pixel normals)".into());
    }
    if let Some(l) = &v.line_attributes {
        out.push(format!("LineAttributes: width {}", l.values().line_width));
    }
    if let Some(p) = &v.point_attributes {
        out.push(format!("PointAttributes: size {}", p.values().point_size));
    }
    out
}

fn label_for_leaf(n: &Node) -> String {
    format!("• {}", title(n))
}

/// The nodes below `n` as the scene graph's walk enters them: a Link shows its SharedGroup.
fn children(ui: &mut egui::Ui, n: &Node, edits: &mut Edits, depth: usize, reveal: &[usize]) {
    for (i, c) in children_of(n, Children::All).iter().enumerate() {
        node(ui, c, &i.to_string(), edits, depth + 1, reveal);
    }
}

/// A swatch with a colour picker and three sliders for a colour in [0, 1]; `Some` with the
/// new colour when one moved.
fn color(ui: &mut egui::Ui, name: &str, c: Vec3) -> Option<Vec3> {
    let mut v = c;
    let mut moved = false;
    ui.horizontal(|ui| {
        let mut rgb = v.to_array();
        if ui
            .color_edit_button_rgb(&mut rgb)
            .on_hover_text("pick the colour")
            .changed()
        {
            v = Vec3::from_array(rgb);
            moved = true;
        }
        ui.label(name);
    });
    for (k, channel) in ["red", "green", "blue"].iter().enumerate() {
        moved |= ui
            .add(egui::Slider::new(&mut v[k], 0.0..=1.0).text(*channel))
            .on_hover_text(format!(
                "{name}: its {channel} part in [0, 1] (calls the setter)"
            ))
            .changed();
    }
    moved.then_some(v)
}

/// Three drag values for a vector; `Some` when one changed.
fn vector(ui: &mut egui::Ui, name: &str, v: Vec3, speed: f64) -> Option<Vec3> {
    let mut v = v;
    let mut moved = false;
    ui.horizontal(|ui| {
        ui.label(name);
        for k in 0..3 {
            moved |= ui
                .add(egui::DragValue::new(&mut v[k]).speed(speed).max_decimals(3))
                .on_hover_text(format!(
                    "{name}: drag sideways or type a value (calls the setter)"
                ))
                .changed();
        }
    });
    moved.then_some(v)
}

/// The Material's live fields, under a header that opens when `reveal` (the probe's shape).
fn material(ui: &mut egui::Ui, id: usize, m: &Material, edits: &mut Edits, reveal: bool) {
    let v = m.values();
    egui::CollapsingHeader::new("Material")
        .id_salt(("material", id))
        .default_open(false)
        .open(reveal.then_some(true))
        .show(ui, |ui| {
            let mut lit = v.lighting_enable;
            if ui
                .checkbox(&mut lit, "lighting enabled")
                .on_hover_text("setLightingEnable: off, the shape shows its colour unlit")
                .changed()
            {
                edits.apply(m.set_lighting_enable(lit));
            }
            if let Some(c) = color(ui, "ambient Ka", v.ambient) {
                edits.apply(m.set_ambient_color(c));
            }
            if let Some(c) = color(ui, "emissive Ke", v.emissive) {
                edits.apply(m.set_emissive_color(c));
            }
            if let Some(c) = color(ui, "diffuse Kd", v.diffuse) {
                edits.apply(m.set_diffuse_color(c));
            }
            if let Some(c) = color(ui, "specular Ks", v.specular) {
                edits.apply(m.set_specular_color(c));
            }
            let mut s = v.shininess;
            // Logarithmic: a small drag near 120 stays near 120, and 1 to 10 is as wide as
            // 10 to 100.
            if ui
                .add(
                    egui::Slider::new(&mut s, 1.0..=128.0)
                        .logarithmic(true)
                        .text("shininess"),
                )
                .on_hover_text("the exponent n of (n·h)^n: larger is a smaller, sharper highlight (setShininess clamps to [1, 128])")
                .changed()
            {
                edits.apply(m.set_shininess(s));
            }
        });
}

/// TextureAttributes' modes by name.
pub const TEXTURE_MODES: [(i32, &str); 5] = [
    (TextureAttributes::REPLACE, "REPLACE"),
    (TextureAttributes::MODULATE, "MODULATE"),
    (TextureAttributes::DECAL, "DECAL"),
    (TextureAttributes::BLEND, "BLEND"),
    (TextureAttributes::COMBINE, "COMBINE"),
];

/// The texture filters by name (the MULTI_LEVEL ones minify only).
const FILTERS: [(i32, &str); 4] = [
    (Texture::BASE_LEVEL_POINT, "BASE_LEVEL_POINT"),
    (Texture::BASE_LEVEL_LINEAR, "BASE_LEVEL_LINEAR"),
    (Texture::MULTI_LEVEL_POINT, "MULTI_LEVEL_POINT"),
    (Texture::MULTI_LEVEL_LINEAR, "MULTI_LEVEL_LINEAR"),
];

/// The boundary modes by name.
const BOUNDARY_MODES: [(i32, &str); 4] = [
    (Texture::WRAP, "WRAP"),
    (Texture::CLAMP, "CLAMP"),
    (Texture::CLAMP_TO_EDGE, "CLAMP_TO_EDGE"),
    (Texture::CLAMP_TO_BOUNDARY, "CLAMP_TO_BOUNDARY"),
];

/// A choice among `options`; the new value when the user picked another.
fn choice(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    name: &str,
    value: i32,
    options: &[(i32, &str)],
) -> Option<i32> {
    let shown = options
        .iter()
        .find(|(v, _)| *v == value)
        .map_or("other", |(_, n)| n);
    let mut picked = value;
    egui::ComboBox::new(id, name)
        .selected_text(shown)
        .show_ui(ui, |ui| {
            for (v, n) in options {
                ui.selectable_value(&mut picked, *v, *n);
            }
        })
        .response
        .on_hover_text(format!("the {name} (calls the setter)"));
    (picked != value).then_some(picked)
}

/// The texture's switch, filters and boundary modes, and the TextureAttributes' mode:
/// REPLACE against MODULATE is the lecture's "a replaced texture drops the lighting".
fn texture(
    ui: &mut egui::Ui,
    id: usize,
    t: &Texture,
    attributes: Option<&TextureAttributes>,
    edits: &mut Edits,
) {
    let v = t.values();
    egui::CollapsingHeader::new("Texture")
        .id_salt(("texture", id))
        .default_open(false)
        .show(ui, |ui| {
            let mut on = v.enable;
            if ui
                .checkbox(&mut on, "enabled")
                .on_hover_text("setEnable: texture the shape or not")
                .changed()
            {
                edits.apply(t.set_enable(on));
            }
            if let Some(ta) = attributes
                && let Some(m) = choice(
                    ui,
                    ("mode", id),
                    "texture mode",
                    ta.values().mode,
                    &TEXTURE_MODES,
                )
            {
                edits.apply(ta.set_texture_mode(m));
            }
            if let Some(f) = choice(ui, ("min", id), "min filter", v.min_filter, &FILTERS) {
                edits.apply(t.set_min_filter(f));
            }
            if let Some(f) = choice(ui, ("mag", id), "mag filter", v.mag_filter, &FILTERS[..2]) {
                edits.apply(t.set_mag_filter(f));
            }
            if let Some(m) = choice(
                ui,
                ("s", id),
                "boundary s",
                v.boundary_mode_s,
                &BOUNDARY_MODES,
            ) {
                edits.apply(t.set_boundary_mode_s(m));
            }
            if let Some(m) = choice(
                ui,
                ("t", id),
                "boundary t",
                v.boundary_mode_t,
                &BOUNDARY_MODES,
            ) {
                edits.apply(t.set_boundary_mode_t(m));
            }
        });
}

fn bounds_text(b: &Option<Bounds>) -> String {
    match b {
        None => "no influencing bounds: it lights nothing".into(),
        Some(Bounds::Sphere(s)) => format!(
            "bounds: sphere at ({:.2}, {:.2}, {:.2}), radius {}",
            s.center.x,
            s.center.y,
            s.center.z,
            if s.radius >= 1e30 {
                format!("{:.3e} (everywhere)", s.radius)
            } else {
                format!("{:.2}", s.radius)
            }
        ),
        Some(Bounds::Box(b)) => format!(
            "bounds: box ({:.2}, {:.2}, {:.2}) to ({:.2}, {:.2}, {:.2})",
            b.lower.x, b.lower.y, b.lower.z, b.upper.x, b.upper.y, b.upper.z
        ),
        Some(Bounds::Polytope(_)) => "bounds: a polytope".into(),
    }
}

fn light(ui: &mut egui::Ui, l: &Light, edits: &mut Edits) {
    let v = l.values();
    let mut on = v.enable;
    if ui
        .checkbox(&mut on, "enabled")
        .on_hover_text("setEnable: switch the light on or off")
        .changed()
    {
        edits.apply(l.set_enable(on));
    }
    ui.label(if v.influencing_bounding_leaf.is_some() {
        "bounds: a BoundingLeaf".to_string()
    } else {
        bounds_text(&v.influencing_bounds)
    });
    if !v.scopes.is_empty() {
        ui.label(format!("scoped to {} group(s)", v.scopes.len()));
    }
    if let Some(c) = color(ui, "colour", v.color) {
        edits.apply(l.set_color(c));
    }
    match v.kind {
        LightKind::Ambient => {}
        LightKind::Directional { direction } => {
            if let Some(d) = vector(ui, "direction", direction, 0.01)
                && let Ok(dl) = DirectionalLight::try_from(l.clone())
            {
                edits.apply(dl.set_direction(d));
            }
        }
        LightKind::Point {
            position,
            attenuation,
        } => {
            if let Ok(pl) = PointLight::try_from(l.clone()) {
                if let Some(p) = vector(ui, "position", position, 0.01) {
                    edits.apply(pl.set_position(p));
                }
                if let Some(a) = vector(ui, "attenuation (c, l, q)", attenuation, 0.01) {
                    edits.apply(pl.set_attenuation(a));
                }
            }
        }
        LightKind::Spot {
            position,
            attenuation,
            direction,
            spread_angle,
            concentration,
        } => {
            if let Ok(sl) = SpotLight::try_from(l.clone()) {
                if let Some(p) = vector(ui, "position", position, 0.01) {
                    edits.apply(sl.set_position(p));
                }
                if let Some(a) = vector(ui, "attenuation (c, l, q)", attenuation, 0.01) {
                    edits.apply(sl.set_attenuation(a));
                }
                if let Some(d) = vector(ui, "direction", direction, 0.01) {
                    edits.apply(sl.set_direction(d));
                }
                let mut deg = spread_angle.to_degrees();
                if ui
                    .add(egui::Slider::new(&mut deg, 0.0..=90.0).text("spread angle (°)"))
                    .on_hover_text("setSpreadAngle: the cone's half angle, the cut-off")
                    .changed()
                {
                    edits.apply(sl.set_spread_angle(deg.to_radians()));
                }
                let mut c = concentration;
                if ui
                    .add(egui::Slider::new(&mut c, 0.0..=128.0).text("concentration"))
                    .on_hover_text("setConcentration: the exponent of cos(θ) inside the cone")
                    .changed()
                {
                    edits.apply(sl.set_concentration(c));
                }
            }
        }
    }
    crate::shadow_view::light_controls(ui, l, edits);
}

/// Every node of `universe`'s graphs, parents before children, through Links too (each
/// node once), by the scene graph's one walk.
pub fn nodes(universe: &SimpleUniverse) -> Vec<Node> {
    let mut out = Vec::new();
    let mut seen = std::collections::HashSet::new();
    walk_roots(&universe.get_locale().roots(), Children::All, &mut |v| {
        let n = v.node();
        // A SharedGroup under several Links is listed (and entered) once.
        if !seen.insert(n.object_id()) {
            return false;
        }
        out.push(n.clone());
        true
    });
    out
}

/// Every light of `universe`, in graph order.
pub fn lights(universe: &SimpleUniverse) -> Vec<Light> {
    nodes(universe)
        .into_iter()
        .filter_map(|n| match n.as_ref_kind() {
            NodeRef::Light(l) => Some(l),
            _ => None,
        })
        .collect()
}

/// The inspector's headers from a branch graph down to the node with `object_id` (the
/// first place it is found), as the tree shows them ("branch graph 1: BranchGroup",
/// "0: TransformGroup", …, "0: Shape3D"), each with its node's object id.
pub fn path_to(universe: &SimpleUniverse, object_id: usize) -> Option<Vec<(String, usize)>> {
    fn find(n: &Node, label: String, id: usize, depth: usize) -> Option<Vec<(String, usize)>> {
        if n.object_id() == id {
            return Some(vec![(label, id)]);
        }
        if depth >= MAX_DEPTH {
            return None;
        }
        children_of(n, Children::All)
            .iter()
            .enumerate()
            .find_map(|(i, c)| find(c, format!("{i}: {}", title(c)), id, depth + 1))
            .map(|mut below| {
                below.insert(0, (label.clone(), n.object_id()));
                below
            })
    }
    universe
        .get_locale()
        .roots()
        .iter()
        .enumerate()
        .find_map(|(i, r)| find(r, format!("branch graph {i}: {}", title(r)), object_id, 0))
}

/// Every Material the shapes of `universe` use, in graph order.
pub fn materials(universe: &SimpleUniverse) -> Vec<Material> {
    nodes(universe)
        .into_iter()
        .filter_map(|n| match n.as_ref_kind() {
            NodeRef::Shape3D(s) => s.appearance_unchecked()?.values().material,
            _ => None,
        })
        .collect()
}
