//! One triangle in one tile: the hierarchical depth test against the tile's farthest depth,
//! two-sided lighting's choice of colours, and the choice of shader.

use super::assembly::{ShapeBuffers, Tri};
use super::fragment::{RasterInput, TilePass, TileTarget};
use super::shaders::{ColorShader, PhongShader, TextureShader, level_of_detail};
use super::spans::{depth_spans, dispatch, prepass_spans};
use super::triangle_setup::{Setup, setup};
use crate::framebuffer::TILE;
use crate::shading::bump::surface_derivatives;
use crate::shading::shadow::ReceiverShadows;
use glam::Vec4Swizzles;
use j3d_core::ShadeModel;

/// Draws triangle `tri` of shape `shape` into the tile; returns the fragments that passed.
pub fn draw_triangle(
    input: &RasterInput,
    shape: usize,
    buf: &ShapeBuffers,
    tri: Tri,
    tile: &mut TileTarget,
    tile_max_depth: &mut f32,
) -> u64 {
    let Some(s) = setup(buf, &tri, tile, input.width, input.height) else {
        return 0;
    };
    let state = &input.states[shape];
    // Hierarchical depth: `tile_max_depth` bounds every depth the tile holds, so a triangle
    // whose nearest point is behind it cannot pass the depth test anywhere in the tile.
    let z_near = s.z[0].min(s.z[1]).min(s.z[2]);
    let z_far = s.z[0].max(s.z[1]).max(s.z[2]);
    if state.depth_test && z_near > *tile_max_depth {
        return 0;
    }
    let fragments = if state.depth_only {
        depth_spans(input, &s, tile)
    } else if let TilePass::DepthPrepass = tile.pass {
        prepass_spans(input, state, &s, tile)
    } else {
        shade_triangle(input, shape, buf, tri, &s, tile)
    };
    // Depths only ever decrease (LESS_OR_EQUAL), so the bound stays valid; a triangle that
    // covers the whole tile lowers it to the triangle's farthest depth.
    let tile_x1 = (tile.x0 as i64 + TILE as i64).min(input.width as i64);
    let tile_y1 = (tile.y0 as i64 + TILE as i64).min(input.height as i64);
    let whole_tile = s.x_lo == tile.x0 as i64
        && s.y_lo == tile.y0 as i64
        && s.x_hi == tile_x1
        && s.y_hi == tile_y1;
    if state.depth_write && s.covers_rect && whole_tile {
        *tile_max_depth = tile_max_depth.min(z_far);
    }
    fragments
}

fn shade_triangle(
    input: &RasterInput,
    shape: usize,
    buf: &ShapeBuffers,
    tri: Tri,
    s: &Setup,
    tile: &mut TileTarget,
) -> u64 {
    let state = &input.states[shape];
    let mut v = tri.v.map(|i| buf.verts[i as usize]);
    let mut provoking = buf.verts[tri.provoking as usize];
    if state.two_sided && tri.back_facing {
        // Two-sided lighting: a face seen from behind shows the colours lit with the flipped
        // normal (per-pixel lighting flips the interpolated normal itself).
        let per_pixel = state.shade == ShadeModel::Phong;
        for vert in v.iter_mut().chain(std::iter::once(&mut provoking)) {
            if per_pixel {
                vert.normal = -vert.normal;
            } else {
                vert.color = vert.back_color;
                vert.specular = vert.back_specular;
            }
        }
    }
    let texturing = input.shapes[shape].appearance.texturing.as_ref();
    let lod = texturing.map_or(0.0, |t| level_of_detail(buf, &tri, t));
    if let (Some(texturing), false) = (texturing, state.shade == ShadeModel::Phong) {
        let colors = if state.shade == ShadeModel::Flat {
            [provoking; 3]
        } else {
            v
        };
        let sh = TextureShader {
            colors,
            tex_coord: v.map(|x| x.tex_coord),
            texturing,
            lod,
        };
        return dispatch(input, state, s, &sh, tile);
    }
    match state.shade {
        ShadeModel::Phong => {
            let sh = PhongShader {
                shape: &input.shapes[shape],
                shape_index: shape as u32,
                v,
                lighting: input.lighting,
                texturing,
                lod,
                bump: input.shapes[shape]
                    .appearance
                    .bump
                    .as_deref()
                    .and_then(|b| {
                        surface_derivatives(v.map(|x| x.eye), v.map(|x| x.tex_coord.xy()))
                            .map(|d| (b, d))
                    }),
                shadows: ReceiverShadows::new(
                    input.shadows,
                    &input.shapes[shape].light_ids,
                    input.shapes[shape].appearance.receives_shadows,
                ),
            };
            dispatch(input, state, s, &sh, tile)
        }
        ShadeModel::Flat => dispatch(
            input,
            state,
            s,
            &ColorShader::new(&provoking, &provoking, &provoking),
            tile,
        ),
        ShadeModel::Gouraud => dispatch(
            input,
            state,
            s,
            &ColorShader::new(&v[0], &v[1], &v[2]),
            tile,
        ),
    }
}
