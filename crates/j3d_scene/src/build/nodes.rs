//! Nodes: groups, shapes, primitives, lights, backgrounds, fogs and interpolators.

use super::geometry::geometry;
use super::transform::{bounds, transform};
use super::{Builder, Built, image_failure, invalid, v3};
use crate::format::grow;
use crate::format::*;
use j3d_core::*;
use j3d_utils::geometry::{Box as BoxShape, ColorCube, Cone, Cylinder, Primitive, Sphere};
use j3d_utils::image::TextureLoader;
use j3d_utils::loaders::objectfile::ObjectFile;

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

fn interpolator(desc: &InterpolatorDesc, target: &TransformGroup) -> Built<Node> {
    let alpha = |a: &AlphaDesc| {
        Alpha::with_phases(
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
        )
    };
    let (behavior, scheduling): (Node, &BoundsDesc) = match desc {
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
            )?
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
            )?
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
            )?
            .as_ref()
            .clone(),
            scheduling_bounds,
        ),
    };
    let as_behavior = match behavior.as_ref_kind() {
        NodeRef::Behavior(b) => b,
        _ => unreachable!("an interpolator is a Behavior"),
    };
    as_behavior.set_scheduling_bounds(bounds(scheduling)?)?;
    Ok(behavior)
}

fn light(
    l: impl Into<Light>,
    enable: bool,
    b: &Option<BoundsDesc>,
    shadow: &Option<ShadowDesc>,
) -> Built<Node> {
    let l: Light = l.into();
    l.set_enable(enable)?;
    if let Some(b) = b {
        l.set_influencing_bounds(bounds(b)?)?;
    }
    if let Some(s) = shadow {
        l.set_shadow(Some(&ShadowAttributes::with_values(ShadowValues {
            map_size: s.map_size,
            constant_bias: s.constant_bias,
            slope_bias: s.slope_bias,
            filter: match s.filter {
                ShadowFilterDesc::Hard => ShadowFilter::Hard,
                ShadowFilterDesc::Pcf(k) => ShadowFilter::Pcf(k),
                ShadowFilterDesc::Poisson(r) => ShadowFilter::Poisson(r),
            },
        })?))?;
    }
    Ok(l.as_ref().clone())
}

impl Builder<'_> {
    pub(super) fn add_children(
        &self,
        group: &impl GroupNode,
        children: &[Located<NodeDesc>],
    ) -> Built<()> {
        for c in children {
            group.add_child(&c.build(|c| self.node(c))?)?;
        }
        Ok(())
    }

    fn appearance_of(&self, a: &Option<Located<AppearanceDesc>>) -> Built<Option<Appearance>> {
        a.as_ref()
            .map(|a| a.build(|a| self.appearance(a)))
            .transpose()
    }

    /// A BranchGroup and its children.
    pub(super) fn branch_group(&self, g: &GroupDesc) -> Built<BranchGroup> {
        let bg = BranchGroup::new();
        named(&bg, &g.name);
        self.add_children(&bg, &g.children)?;
        Ok(bg)
    }

    /// The node of an entry, with everything under it.
    fn node(&self, d: &NodeDesc) -> Built<Node> {
        grow(|| self.node_here(d))
    }

    fn node_here(&self, d: &NodeDesc) -> Built<Node> {
        Ok(match d {
            NodeDesc::BranchGroup(g) => self.branch_group(g)?.as_ref().clone(),
            NodeDesc::Group(g) => {
                let group = Group::new();
                named(&group, &g.name);
                self.add_children(&group, &g.children)?;
                group.as_ref().clone()
            }
            NodeDesc::TransformGroup(t) => {
                let tg = TransformGroup::new();
                named(&tg, &t.name);
                tg.set_transform(&transform(&t.transform)?)?;
                if !t.interpolators.is_empty() {
                    tg.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
                }
                for i in &t.interpolators {
                    tg.add_child(&i.build(|i| interpolator(i, &tg))?)?;
                }
                self.add_children(&tg, &t.children)?;
                tg.as_ref().clone()
            }
            NodeDesc::Switch(s) => {
                let sw = Switch::new();
                named(&sw, &s.name);
                self.add_children(&sw, &s.children)?;
                sw.set_which_child(s.which_child)?;
                sw.as_ref().clone()
            }
            NodeDesc::Shape3D(s) => {
                let shape = Shape3D::new(
                    Some(s.geometry.build(geometry)?),
                    self.appearance_of(&s.appearance)?,
                );
                named(&shape, &s.name);
                shape.as_ref().clone()
            }
            NodeDesc::Sphere(s) => Sphere::with_divisions(
                s.radius,
                flags(&s.flags),
                s.divisions,
                self.appearance_of(&s.appearance)?,
            )?
            .as_ref()
            .clone(),
            NodeDesc::Box(b) => BoxShape::with_flags(
                b.xdim,
                b.ydim,
                b.zdim,
                flags(&b.flags),
                self.appearance_of(&b.appearance)?,
            )?
            .as_ref()
            .clone(),
            NodeDesc::Cylinder(c) => Cylinder::with_flags(
                c.radius,
                c.height,
                flags(&c.flags),
                self.appearance_of(&c.appearance)?,
            )?
            .as_ref()
            .clone(),
            NodeDesc::Cone(c) => Cone::with_flags(
                c.radius,
                c.height,
                flags(&c.flags),
                self.appearance_of(&c.appearance)?,
            )?
            .as_ref()
            .clone(),
            NodeDesc::ColorCube(c) => ColorCube::with_scale(c.scale)?.as_ref().clone(),
            NodeDesc::AmbientLight(l) => light(
                AmbientLight::with_color(v3(l.color))?,
                l.enable,
                &l.influencing_bounds,
                &None,
            )?,
            NodeDesc::DirectionalLight(l) => light(
                DirectionalLight::with_direction(v3(l.color), v3(l.direction))?,
                l.enable,
                &l.influencing_bounds,
                &l.shadow,
            )?,
            NodeDesc::PointLight(l) => light(
                PointLight::with_position(v3(l.color), v3(l.position), v3(l.attenuation))?,
                l.enable,
                &l.influencing_bounds,
                &l.shadow,
            )?,
            NodeDesc::SpotLight(l) => light(
                SpotLight::with_cone(
                    v3(l.color),
                    v3(l.position),
                    v3(l.attenuation),
                    v3(l.direction),
                    l.spread_angle,
                    l.concentration,
                )?,
                l.enable,
                &l.influencing_bounds,
                &l.shadow,
            )?,
            NodeDesc::Background(b) => {
                let bg = match &b.image {
                    None => Background::with_color(v3(b.color))?,
                    Some(file) => {
                        let image = TextureLoader::from_file(self.resolve("image", file)?, 0)
                            .and_then(|t| t.get_image())
                            .map_err(image_failure(file))?;
                        let bg = Background::with_image(&image);
                        bg.set_color(v3(b.color))?;
                        bg.set_image_scale_mode(match b.image_scale_mode {
                            ScaleModeDesc::SCALE_NONE => Background::SCALE_NONE,
                            ScaleModeDesc::SCALE_FIT_MIN => Background::SCALE_FIT_MIN,
                            ScaleModeDesc::SCALE_FIT_MAX => Background::SCALE_FIT_MAX,
                            ScaleModeDesc::SCALE_FIT_ALL => Background::SCALE_FIT_ALL,
                            ScaleModeDesc::SCALE_REPEAT => Background::SCALE_REPEAT,
                            ScaleModeDesc::SCALE_NONE_CENTER => Background::SCALE_NONE_CENTER,
                        })?;
                        bg
                    }
                };
                bg.set_application_bounds(bounds(&b.application_bounds)?)?;
                bg.as_ref().clone()
            }
            NodeDesc::LinearFog(f) => {
                let fog =
                    LinearFog::with_distances(v3(f.color), f.front_distance, f.back_distance)?;
                fog.set_influencing_bounds(bounds(&f.influencing_bounds)?)?;
                fog.as_ref().clone()
            }
            NodeDesc::ExponentialFog(f) => {
                let fog = ExponentialFog::with_density(v3(f.color), f.density)?;
                fog.set_influencing_bounds(bounds(&f.influencing_bounds)?)?;
                fog.as_ref().clone()
            }
            NodeDesc::Link(l) => {
                let link = self.link(&l.shared_group)?;
                named(&link, &l.name);
                link.as_ref().clone()
            }
            NodeDesc::ObjectFile(o) => self.object_file(o)?.as_ref().clone(),
        })
    }

    /// The scene group of an OBJ model, loaded as `new ObjectFile(flags, creaseAngle)`
    /// loads it.
    fn object_file(&self, o: &ObjectFileDesc) -> Built<BranchGroup> {
        if !(0.0..=std::f64::consts::PI).contains(&o.crease_angle) {
            return Err(invalid(
                "crease_angle",
                format!("{} is not an angle of 0 to π radians", o.crease_angle),
            ));
        }
        let flags = o
            .flags
            .iter()
            .map(|f| match f {
                ObjectFileFlag::RESIZE => ObjectFile::RESIZE,
                ObjectFileFlag::TRIANGULATE => ObjectFile::TRIANGULATE,
                ObjectFileFlag::REVERSE => ObjectFile::REVERSE,
                ObjectFileFlag::STRIPIFY => ObjectFile::STRIPIFY,
            })
            .fold(0, |a, b| a | b);
        let path = self.resolve("file", &o.file)?;
        let model = ObjectFile::with_crease_angle(flags, o.crease_angle).load(path)?;
        let group = model.get_scene_group().clone();
        named(&group, &o.name);
        Ok(group)
    }
}
