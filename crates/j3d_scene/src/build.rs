//! Building the scene graph from the file's descriptions, through the API. Every node is
//! built as soon as it has been read, so a value the API refuses (a negative radius, a
//! shininess that is not a number, a texture file that cannot be read) is reported by the
//! reader at its place in the file.

use crate::format::*;
use glam::{DMat4, DVec3, Vec2, Vec3, Vec4};
use j3d_core::*;
use j3d_utils::geometry::{Box as BoxShape, ColorCube, Cone, Cylinder, Primitive, Sphere};
use j3d_utils::image::TextureLoader;
use serde::Deserialize;
use std::cell::RefCell;
use std::path::{Path, PathBuf};

thread_local! {
    /// The directory of the scene file being read (image files are relative to it).
    static BASE: RefCell<PathBuf> = RefCell::new(PathBuf::from("."));
}

/// Sets the directory relative file names are resolved against while `f` runs.
pub(crate) fn with_base<T>(dir: &Path, f: impl FnOnce() -> T) -> T {
    let old = BASE.with(|b| b.replace(dir.to_path_buf()));
    let out = f();
    BASE.with(|b| *b.borrow_mut() = old);
    out
}

fn resolve(file: &str) -> PathBuf {
    BASE.with(|b| b.borrow().join(file))
}

/// A node built from the file.
#[derive(Deserialize)]
#[serde(try_from = "NodeDesc")]
pub struct BuiltNode(pub Node);

/// A branch graph built from the file.
#[derive(Deserialize)]
#[serde(try_from = "NodeDesc")]
pub struct BuiltBranch(pub BranchGroup);

/// A geometry array built from the file.
#[derive(Deserialize)]
#[serde(try_from = "GeometryDesc")]
pub struct BuiltGeometry(pub GeometryArray);

/// An appearance built from the file.
#[derive(Deserialize)]
#[serde(try_from = "AppearanceDesc")]
pub struct BuiltAppearance(pub Appearance);

macro_rules! opaque_debug {
    ($($t:ident),*) => {$(
        impl std::fmt::Debug for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(stringify!($t))
            }
        }
    )*};
}
opaque_debug!(BuiltNode, BuiltBranch, BuiltGeometry, BuiltAppearance);

type Built<T> = std::result::Result<T, String>;

/// `new TriangleArray(vertexCount, vertexFormat)` and its siblings.
type ArrayConstructor = fn(i32, i32) -> Result<GeometryArray>;

fn api<T>(r: Result<T>) -> Built<T> {
    r.map_err(|e| e.to_string())
}

fn v3(t: Triple) -> Vec3 {
    Vec3::new(t.0, t.1, t.2)
}

fn d3(t: (f64, f64, f64)) -> DVec3 {
    DVec3::new(t.0, t.1, t.2)
}

fn v4(t: (f32, f32, f32, f32)) -> Vec4 {
    Vec4::new(t.0, t.1, t.2, t.3)
}

/// A TextureLoader for `file`, with the format string and flags of `t`.
fn loader(file: &str, t: &TextureDesc, mipmap: bool) -> Built<TextureLoader> {
    let flags = if mipmap {
        TextureLoader::GENERATE_MIPMAP
    } else {
        0
    } | if t.y_up { TextureLoader::Y_UP } else { 0 };
    api(match &t.format {
        Some(f) => TextureLoader::from_file_with_format(resolve(file), f, flags),
        None => TextureLoader::from_file(resolve(file), flags),
    })
}

/// The Texture2D or TextureCubeMap of a texture entry, with its modes.
fn texture(t: &TextureDesc) -> Built<Texture> {
    let tex: Texture = match (&t.file, &t.cube_faces) {
        (Some(file), None) => api(loader(file, t, t.generate_mipmap)?.get_texture())?.into(),
        (None, Some(faces)) => {
            if faces.len() != 6 {
                return Err(format!(
                    "cube_faces needs six files (POSITIVE_X … NEGATIVE_Z), got {}",
                    faces.len()
                ));
            }
            if t.generate_mipmap {
                return Err("generate_mipmap works for a single file (TextureLoader.getTexture), not for cube_faces".into());
            }
            let images = faces
                .iter()
                .map(|f| api(loader(f, t, false)?.get_image()))
                .collect::<Built<Vec<_>>>()?;
            let size = images[0].get_width();
            let alpha = images
                .iter()
                .any(|i| ImageComponent2D::format_has_alpha(i.get_format()));
            let format = match t.format.as_deref() {
                Some(f) => api(TextureLoader::formats(f))?.1,
                None if alpha => Texture::RGBA,
                None => Texture::RGB,
            };
            let cube = api(TextureCubeMap::new(
                Texture::BASE_LEVEL,
                format,
                size as i32,
            ))?;
            for (face, image) in images.iter().enumerate() {
                api(cube.set_image(0, face, image)).map_err(|e| format!("{}: {e}", faces[face]))?;
            }
            cube.into()
        }
        _ => return Err("a texture needs either `file` or `cube_faces`".into()),
    };
    let boundary = |m: BoundaryModeDesc| match m {
        BoundaryModeDesc::WRAP => Texture::WRAP,
        BoundaryModeDesc::CLAMP => Texture::CLAMP,
        BoundaryModeDesc::CLAMP_TO_EDGE => Texture::CLAMP_TO_EDGE,
        BoundaryModeDesc::CLAMP_TO_BOUNDARY => Texture::CLAMP_TO_BOUNDARY,
    };
    let filter = |f: FilterDesc| match f {
        FilterDesc::FASTEST => Texture::FASTEST,
        FilterDesc::NICEST => Texture::NICEST,
        FilterDesc::BASE_LEVEL_POINT => Texture::BASE_LEVEL_POINT,
        FilterDesc::BASE_LEVEL_LINEAR => Texture::BASE_LEVEL_LINEAR,
        FilterDesc::MULTI_LEVEL_POINT => Texture::MULTI_LEVEL_POINT,
        FilterDesc::MULTI_LEVEL_LINEAR => Texture::MULTI_LEVEL_LINEAR,
    };
    api(tex.set_boundary_mode_s(boundary(t.boundary_mode_s)))?;
    api(tex.set_boundary_mode_t(boundary(t.boundary_mode_t)))?;
    if let Some(c) = t.boundary_color {
        api(tex.set_boundary_color(v4(c)))?;
    }
    if let Some(f) = t.min_filter {
        api(tex.set_min_filter(filter(f)))?;
    }
    if let Some(f) = t.mag_filter {
        api(tex.set_mag_filter(filter(f)))?;
    }
    Ok(tex)
}

/// The TextureAttributes of an entry: mode, blend colour, transform and COMBINE.
fn texture_attributes(t: &TextureAttributesDesc) -> Built<TextureAttributes> {
    let ta = TextureAttributes::new();
    api(ta.set_texture_mode(match t.texture_mode {
        TextureModeDesc::MODULATE => TextureAttributes::MODULATE,
        TextureModeDesc::DECAL => TextureAttributes::DECAL,
        TextureModeDesc::BLEND => TextureAttributes::BLEND,
        TextureModeDesc::REPLACE => TextureAttributes::REPLACE,
        TextureModeDesc::COMBINE => TextureAttributes::COMBINE,
    }))?;
    if let Some(c) = t.blend_color {
        api(ta.set_texture_blend_color(v4(c)))?;
    }
    if !t.transform.is_empty() {
        api(ta.set_texture_transform(&transform(&t.transform)?))?;
    }
    if let Some(c) = &t.combine {
        use TextureAttributes as T;
        let mode = |m: CombineModeDesc| match m {
            CombineModeDesc::COMBINE_REPLACE => T::COMBINE_REPLACE,
            CombineModeDesc::COMBINE_MODULATE => T::COMBINE_MODULATE,
            CombineModeDesc::COMBINE_ADD => T::COMBINE_ADD,
            CombineModeDesc::COMBINE_ADD_SIGNED => T::COMBINE_ADD_SIGNED,
            CombineModeDesc::COMBINE_SUBTRACT => T::COMBINE_SUBTRACT,
            CombineModeDesc::COMBINE_INTERPOLATE => T::COMBINE_INTERPOLATE,
            CombineModeDesc::COMBINE_DOT3 => T::COMBINE_DOT3,
        };
        let source = |s: CombineSourceDesc| match s {
            CombineSourceDesc::COMBINE_OBJECT_COLOR => T::COMBINE_OBJECT_COLOR,
            CombineSourceDesc::COMBINE_TEXTURE_COLOR => T::COMBINE_TEXTURE_COLOR,
            CombineSourceDesc::COMBINE_CONSTANT_COLOR => T::COMBINE_CONSTANT_COLOR,
            CombineSourceDesc::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE => {
                T::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE
            }
        };
        let function = |f: CombineFunctionDesc| match f {
            CombineFunctionDesc::COMBINE_SRC_COLOR => T::COMBINE_SRC_COLOR,
            CombineFunctionDesc::COMBINE_ONE_MINUS_SRC_COLOR => T::COMBINE_ONE_MINUS_SRC_COLOR,
            CombineFunctionDesc::COMBINE_SRC_ALPHA => T::COMBINE_SRC_ALPHA,
            CombineFunctionDesc::COMBINE_ONE_MINUS_SRC_ALPHA => T::COMBINE_ONE_MINUS_SRC_ALPHA,
        };
        let three = |what: &str, n: usize| {
            if n == 3 {
                Ok(())
            } else {
                Err(format!("combine {what} needs three entries, got {n}"))
            }
        };
        three("rgb_source", c.rgb_source.len())?;
        three("alpha_source", c.alpha_source.len())?;
        three("rgb_function", c.rgb_function.len())?;
        three("alpha_function", c.alpha_function.len())?;
        api(ta.set_combine_rgb_mode(mode(c.rgb_mode)))?;
        api(ta.set_combine_alpha_mode(mode(c.alpha_mode)))?;
        for i in 0..3 {
            api(ta.set_combine_rgb_source(i, source(c.rgb_source[i])))?;
            api(ta.set_combine_alpha_source(i, source(c.alpha_source[i])))?;
            api(ta.set_combine_rgb_function(i, function(c.rgb_function[i])))?;
            api(ta.set_combine_alpha_function(i, function(c.alpha_function[i])))?;
        }
        api(ta.set_combine_rgb_scale(c.rgb_scale))?;
        api(ta.set_combine_alpha_scale(c.alpha_scale))?;
    }
    Ok(ta)
}

/// The Transform3D of a list of steps, `S₁·S₂·…·Sₙ`.
pub fn transform(steps: &[Step]) -> Built<Transform3D> {
    let mut m = DMat4::IDENTITY;
    for s in steps {
        let step = match s {
            Step::RotX(a) => DMat4::from_rotation_x(*a),
            Step::RotY(a) => DMat4::from_rotation_y(*a),
            Step::RotZ(a) => DMat4::from_rotation_z(*a),
            Step::Translation(x, y, z) => DMat4::from_translation(DVec3::new(*x, *y, *z)),
            Step::Scale(s) => DMat4::from_scale(DVec3::splat(*s)),
            Step::ScaleXYZ(x, y, z) => DMat4::from_scale(DVec3::new(*x, *y, *z)),
            Step::AxisAngle(x, y, z, a) => {
                let axis = DVec3::new(*x, *y, *z);
                if axis.length_squared() == 0.0 || !axis.is_finite() {
                    return Err(format!("AxisAngle: the axis {axis} has no direction"));
                }
                DMat4::from_axis_angle(axis.normalize(), *a)
            }
            Step::LookAt { eye, center, up } => {
                let mut t = Transform3D::new();
                t.look_at(d3(*eye), d3(*center), d3(*up));
                t.matrix()
            }
            Step::Matrix(v) => {
                let v: [f64; 16] = v
                    .as_slice()
                    .try_into()
                    .map_err(|_| format!("Matrix needs 16 numbers, got {}", v.len()))?;
                Transform3D::from_row_major(v).matrix()
            }
        };
        m *= step;
    }
    let t = Transform3D::from_matrix(m);
    api(t.validate_for_transform_group())?;
    Ok(t)
}

/// The Bounds of a description.
pub fn bounds(b: &BoundsDesc) -> Built<Bounds> {
    match b {
        BoundsDesc::BoundingSphere { center, radius } => {
            if !(radius.is_finite() || *radius == f64::INFINITY) || !d3(*center).is_finite() {
                return Err(format!(
                    "BoundingSphere at {center:?} with radius {radius} is not finite"
                ));
            }
            Ok(BoundingSphere::new(d3(*center), *radius).into())
        }
        BoundsDesc::BoundingBox { lower, upper } => {
            if !d3(*lower).is_finite() || !d3(*upper).is_finite() {
                return Err("BoundingBox corners must be finite".into());
            }
            Ok(BoundingBox::new(d3(*lower), d3(*upper)).into())
        }
        BoundsDesc::Everywhere => Ok(BoundingSphere::new(DVec3::ZERO, f64::MAX).into()),
    }
}

fn flags(f: &[PrimitiveFlag]) -> i32 {
    if f.is_empty() {
        return Primitive::GENERATE_NORMALS;
    }
    f.iter()
        .map(|f| match f {
            PrimitiveFlag::GENERATE_NORMALS => Primitive::GENERATE_NORMALS,
            PrimitiveFlag::GENERATE_TEXTURE_COORDS => Primitive::GENERATE_TEXTURE_COORDS,
            PrimitiveFlag::GENERATE_NORMALS_INWARD => Primitive::GENERATE_NORMALS_INWARD,
            PrimitiveFlag::GENERATE_TEXTURE_COORDS_Y_UP => Primitive::GENERATE_TEXTURE_COORDS_Y_UP,
        })
        .fold(0, |a, b| a | b)
}

fn named(node: &Node, name: &Option<String>) {
    if let Some(n) = name {
        node.set_name(n.clone());
    }
}

fn add_children(group: &impl GroupNode, children: Vec<BuiltNode>) -> Built<()> {
    for c in children {
        api(group.add_child(&c.0))?;
    }
    Ok(())
}

fn appearance(a: Option<BuiltAppearance>) -> Option<Appearance> {
    a.map(|a| a.0)
}

fn interpolator(desc: InterpolatorDesc, target: &TransformGroup) -> Built<Node> {
    let alpha = |a: &AlphaDesc| {
        api(Alpha::with_phases(
            a.loop_count,
            a.mode,
            a.trigger_time,
            a.phase_delay_duration,
            a.increasing_alpha_duration,
            a.increasing_alpha_ramp_duration,
            a.alpha_at_one_duration,
            a.decreasing_alpha_duration,
            a.decreasing_alpha_ramp_duration,
            a.alpha_at_zero_duration,
        ))
    };
    let (behavior, scheduling): (Node, &BoundsDesc) = match &desc {
        InterpolatorDesc::RotationInterpolator {
            alpha: a,
            axis,
            minimum_angle,
            maximum_angle,
            scheduling_bounds,
        } => (
            RotationInterpolator::with_axis(
                &alpha(a)?,
                target,
                &transform(axis)?,
                *minimum_angle,
                *maximum_angle,
            )
            .as_ref()
            .clone(),
            scheduling_bounds,
        ),
        InterpolatorDesc::PositionInterpolator {
            alpha: a,
            axis,
            start_position,
            end_position,
            scheduling_bounds,
        } => (
            PositionInterpolator::with_axis(
                &alpha(a)?,
                target,
                &transform(axis)?,
                *start_position,
                *end_position,
            )
            .as_ref()
            .clone(),
            scheduling_bounds,
        ),
        InterpolatorDesc::ScaleInterpolator {
            alpha: a,
            axis,
            minimum_scale,
            maximum_scale,
            scheduling_bounds,
        } => (
            ScaleInterpolator::with_axis(
                &alpha(a)?,
                target,
                &transform(axis)?,
                *minimum_scale,
                *maximum_scale,
            )
            .as_ref()
            .clone(),
            scheduling_bounds,
        ),
    };
    let as_behavior = match behavior.as_ref_kind() {
        NodeRef::Behavior(b) => b,
        _ => unreachable!("an interpolator is a Behavior"),
    };
    api(as_behavior.set_scheduling_bounds(bounds(scheduling)?))?;
    Ok(behavior)
}

fn light(l: impl Into<Light>, enable: bool, b: &Option<BoundsDesc>) -> Built<Node> {
    let l: Light = l.into();
    api(l.set_enable(enable))?;
    if let Some(b) = b {
        api(l.set_influencing_bounds(bounds(b)?))?;
    }
    Ok(l.as_ref().clone())
}

impl TryFrom<NodeDesc> for BuiltNode {
    type Error = String;
    fn try_from(d: NodeDesc) -> Built<BuiltNode> {
        let node: Node = match d {
            d @ NodeDesc::BranchGroup(_) => BuiltBranch::try_from(d)?.0.as_ref().clone(),
            NodeDesc::Group(g) => {
                let group = Group::new();
                named(&group, &g.name);
                add_children(&group, g.children)?;
                group.as_ref().clone()
            }
            NodeDesc::TransformGroup(t) => {
                let tg = TransformGroup::new();
                named(&tg, &t.name);
                api(tg.set_transform(&transform(&t.transform)?))?;
                if !t.interpolators.is_empty() {
                    api(tg.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE))?;
                }
                for i in t.interpolators {
                    api(tg.add_child(&interpolator(i, &tg)?))?;
                }
                add_children(&tg, t.children)?;
                tg.as_ref().clone()
            }
            NodeDesc::Switch(s) => {
                let sw = Switch::new();
                named(&sw, &s.name);
                add_children(&sw, s.children)?;
                api(sw.set_which_child(s.which_child))?;
                sw.as_ref().clone()
            }
            NodeDesc::Shape3D(s) => {
                let shape = Shape3D::new(Some(s.geometry.0), appearance(s.appearance));
                named(&shape, &s.name);
                shape.as_ref().clone()
            }
            NodeDesc::Sphere(s) => api(Sphere::with_divisions(
                s.radius,
                flags(&s.flags),
                s.divisions,
                appearance(s.appearance),
            ))?
            .as_ref()
            .clone(),
            NodeDesc::Box(b) => api(BoxShape::with_flags(
                b.xdim,
                b.ydim,
                b.zdim,
                flags(&b.flags),
                appearance(b.appearance),
            ))?
            .as_ref()
            .clone(),
            NodeDesc::Cylinder(c) => api(Cylinder::with_flags(
                c.radius,
                c.height,
                flags(&c.flags),
                appearance(c.appearance),
            ))?
            .as_ref()
            .clone(),
            NodeDesc::Cone(c) => api(Cone::with_flags(
                c.radius,
                c.height,
                flags(&c.flags),
                appearance(c.appearance),
            ))?
            .as_ref()
            .clone(),
            NodeDesc::ColorCube(c) => api(ColorCube::with_scale(c.scale))?.as_ref().clone(),
            NodeDesc::AmbientLight(l) => light(
                api(AmbientLight::with_color(v3(l.color)))?,
                l.enable,
                &l.influencing_bounds,
            )?,
            NodeDesc::DirectionalLight(l) => light(
                api(DirectionalLight::with_direction(
                    v3(l.color),
                    v3(l.direction),
                ))?,
                l.enable,
                &l.influencing_bounds,
            )?,
            NodeDesc::PointLight(l) => light(
                api(PointLight::with_position(
                    v3(l.color),
                    v3(l.position),
                    v3(l.attenuation),
                ))?,
                l.enable,
                &l.influencing_bounds,
            )?,
            NodeDesc::SpotLight(l) => light(
                api(SpotLight::with_cone(
                    v3(l.color),
                    v3(l.position),
                    v3(l.attenuation),
                    v3(l.direction),
                    l.spread_angle,
                    l.concentration,
                ))?,
                l.enable,
                &l.influencing_bounds,
            )?,
            NodeDesc::Background(b) => {
                let bg = match &b.image {
                    None => api(Background::with_color(v3(b.color)))?,
                    Some(file) => {
                        let image =
                            api(TextureLoader::from_file(resolve(file), 0)
                                .and_then(|t| t.get_image()))?;
                        let bg = Background::with_image(&image);
                        api(bg.set_color(v3(b.color)))?;
                        api(bg.set_image_scale_mode(match b.image_scale_mode {
                            ScaleModeDesc::SCALE_NONE => Background::SCALE_NONE,
                            ScaleModeDesc::SCALE_FIT_MIN => Background::SCALE_FIT_MIN,
                            ScaleModeDesc::SCALE_FIT_MAX => Background::SCALE_FIT_MAX,
                            ScaleModeDesc::SCALE_FIT_ALL => Background::SCALE_FIT_ALL,
                            ScaleModeDesc::SCALE_REPEAT => Background::SCALE_REPEAT,
                            ScaleModeDesc::SCALE_NONE_CENTER => Background::SCALE_NONE_CENTER,
                        }))?;
                        bg
                    }
                };
                api(bg.set_application_bounds(bounds(&b.application_bounds)?))?;
                bg.as_ref().clone()
            }
            NodeDesc::LinearFog(f) => {
                let fog = api(LinearFog::with_distances(
                    v3(f.color),
                    f.front_distance,
                    f.back_distance,
                ))?;
                api(fog.set_influencing_bounds(bounds(&f.influencing_bounds)?))?;
                fog.as_ref().clone()
            }
            NodeDesc::ExponentialFog(f) => {
                let fog = api(ExponentialFog::with_density(v3(f.color), f.density))?;
                api(fog.set_influencing_bounds(bounds(&f.influencing_bounds)?))?;
                fog.as_ref().clone()
            }
        };
        Ok(BuiltNode(node))
    }
}

impl TryFrom<NodeDesc> for BuiltBranch {
    type Error = String;
    fn try_from(d: NodeDesc) -> Built<BuiltBranch> {
        let NodeDesc::BranchGroup(g) = d else {
            return Err("a branch graph must be a BranchGroup".into());
        };
        let bg = BranchGroup::new();
        named(&bg, &g.name);
        add_children(&bg, g.children)?;
        Ok(BuiltBranch(bg))
    }
}

impl TryFrom<GeometryDesc> for BuiltGeometry {
    type Error = String;
    fn try_from(d: GeometryDesc) -> Built<BuiltGeometry> {
        let (data, make): (VertexData, ArrayConstructor) = match d {
            GeometryDesc::TriangleArray(v) => (v, TriangleArray::new),
            GeometryDesc::QuadArray(v) => (v, QuadArray::new),
            GeometryDesc::LineArray(v) => (v, LineArray::new),
            GeometryDesc::PointArray(v) => (v, PointArray::new),
        };
        let n = data.coordinates.len();
        for (what, len) in [
            ("normals", data.normals.len()),
            ("colors", data.colors.len()),
            ("texture_coordinates", data.texture_coordinates.len()),
        ] {
            if len != 0 && len != n {
                return Err(format!(
                    "{n} coordinates but {len} {what}: give one per vertex or none"
                ));
            }
        }
        let mut format = GeometryArray::COORDINATES;
        if !data.normals.is_empty() {
            format |= GeometryArray::NORMALS;
        }
        if !data.colors.is_empty() {
            format |= GeometryArray::COLOR_3;
        }
        if !data.texture_coordinates.is_empty() {
            format |= GeometryArray::TEXTURE_COORDINATE_2;
        }
        let count = i32::try_from(n).map_err(|_| format!("{n} vertices are too many"))?;
        let g = api(make(count, format))?;
        let pts: Vec<Vec3> = data.coordinates.iter().map(|&t| v3(t)).collect();
        api(g.set_coordinates(0, &pts))?;
        if !data.normals.is_empty() {
            let ns: Vec<Vec3> = data.normals.iter().map(|&t| v3(t)).collect();
            api(g.set_normals(0, &ns))?;
        }
        if !data.colors.is_empty() {
            let cs: Vec<Vec3> = data.colors.iter().map(|&t| v3(t)).collect();
            api(g.set_colors3(0, &cs))?;
        }
        if !data.texture_coordinates.is_empty() {
            let ts: Vec<Vec2> = data
                .texture_coordinates
                .iter()
                .map(|&(s, t)| Vec2::new(s, t))
                .collect();
            api(g.set_texture_coordinates(0, &ts))?;
        }
        Ok(BuiltGeometry(g))
    }
}

impl TryFrom<AppearanceDesc> for BuiltAppearance {
    type Error = String;
    fn try_from(d: AppearanceDesc) -> Built<BuiltAppearance> {
        let app = Appearance::new();
        if let Some(m) = d.material {
            let mat = api(Material::with_colors(
                v3(m.ambient_color),
                v3(m.emissive_color),
                v3(m.diffuse_color),
                v3(m.specular_color),
                m.shininess,
            ))?;
            api(mat.set_lighting_enable(m.lighting_enable))?;
            api(app.set_material(mat))?;
        }
        if let Some(c) = d.coloring_attributes {
            let model = match c.shade_model {
                ShadeModelDesc::FASTEST => ColoringAttributes::FASTEST,
                ShadeModelDesc::NICEST => ColoringAttributes::NICEST,
                ShadeModelDesc::SHADE_FLAT => ColoringAttributes::SHADE_FLAT,
                ShadeModelDesc::SHADE_GOURAUD => ColoringAttributes::SHADE_GOURAUD,
                ShadeModelDesc::SHADE_PHONG => ColoringAttributes::SHADE_PHONG,
            };
            api(
                app.set_coloring_attributes(api(ColoringAttributes::with_color(
                    v3(c.color),
                    model,
                ))?),
            )?;
        }
        if let Some(t) = d.transparency_attributes {
            let mode = match t.transparency_mode {
                TransparencyModeDesc::FASTEST => TransparencyAttributes::FASTEST,
                TransparencyModeDesc::NICEST => TransparencyAttributes::NICEST,
                TransparencyModeDesc::SCREEN_DOOR => TransparencyAttributes::SCREEN_DOOR,
                TransparencyModeDesc::BLENDED => TransparencyAttributes::BLENDED,
                TransparencyModeDesc::NONE => TransparencyAttributes::NONE,
            };
            api(
                app.set_transparency_attributes(api(TransparencyAttributes::with_mode(
                    mode,
                    t.transparency,
                ))?),
            )?;
        }
        if let Some(p) = d.polygon_attributes {
            let pa = PolygonAttributes::new();
            api(pa.set_polygon_mode(match p.polygon_mode {
                PolygonModeDesc::POLYGON_POINT => PolygonAttributes::POLYGON_POINT,
                PolygonModeDesc::POLYGON_LINE => PolygonAttributes::POLYGON_LINE,
                PolygonModeDesc::POLYGON_FILL => PolygonAttributes::POLYGON_FILL,
            }))?;
            api(pa.set_cull_face(match p.cull_face {
                CullFaceDesc::CULL_NONE => PolygonAttributes::CULL_NONE,
                CullFaceDesc::CULL_BACK => PolygonAttributes::CULL_BACK,
                CullFaceDesc::CULL_FRONT => PolygonAttributes::CULL_FRONT,
            }))?;
            api(pa.set_back_face_normal_flip(p.back_face_normal_flip))?;
            api(app.set_polygon_attributes(pa))?;
        }
        if let Some(r) = d.rendering_attributes {
            let ra = RenderingAttributes::new();
            api(ra.set_depth_buffer_enable(r.depth_buffer_enable))?;
            api(ra.set_depth_buffer_write_enable(r.depth_buffer_write_enable))?;
            api(ra.set_ignore_vertex_colors(r.ignore_vertex_colors))?;
            api(ra.set_visible(r.visible))?;
            api(app.set_rendering_attributes(ra))?;
        }
        if let Some(t) = d.texture {
            api(app.set_texture(texture(&t)?))?;
        }
        if let Some(t) = d.texture_attributes {
            api(app.set_texture_attributes(texture_attributes(&t)?))?;
        }
        if let Some(g) = d.tex_coord_generation {
            let mode = match g.gen_mode {
                GenModeDesc::OBJECT_LINEAR => TexCoordGeneration::OBJECT_LINEAR,
                GenModeDesc::EYE_LINEAR => TexCoordGeneration::EYE_LINEAR,
                GenModeDesc::SPHERE_MAP => TexCoordGeneration::SPHERE_MAP,
                GenModeDesc::NORMAL_MAP => TexCoordGeneration::NORMAL_MAP,
                GenModeDesc::REFLECTION_MAP => TexCoordGeneration::REFLECTION_MAP,
            };
            let format = match g.format {
                CoordinatesDesc::TEXTURE_COORDINATE_2 => TexCoordGeneration::TEXTURE_COORDINATE_2,
                CoordinatesDesc::TEXTURE_COORDINATE_3 => TexCoordGeneration::TEXTURE_COORDINATE_3,
                CoordinatesDesc::TEXTURE_COORDINATE_4 => TexCoordGeneration::TEXTURE_COORDINATE_4,
            };
            let tcg = api(TexCoordGeneration::with_planes(
                mode,
                format,
                [g.plane_s, g.plane_t, g.plane_r, g.plane_q].map(v4),
            ))?;
            api(app.set_tex_coord_generation(tcg))?;
        }
        if let Some(l) = d.line_attributes {
            api(app.set_line_attributes(api(LineAttributes::with_width(l.line_width))?))?;
        }
        if let Some(p) = d.point_attributes {
            api(app.set_point_attributes(api(PointAttributes::with_size(p.point_size))?))?;
        }
        Ok(BuiltAppearance(app))
    }
}
