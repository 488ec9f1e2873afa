//! A renderer that keeps its vectors in glam, nalgebra or cgmath hands them
//! to projcap through `mint` (feature `mint`): each of those crates converts
//! its 3-vector into `mint::Vector3`, and projcap's `Vec3` converts from and
//! into it. Run with `cargo run --example mint_interop --features mint`.

use projcap::{Cap, ParallelMap, Sampler, Vec3};

fn main() -> Result<(), projcap::CapError> {
    // What `glam::Vec3::into()` (glam's "mint" feature) would produce.
    let point = mint::Vector3 {
        x: 0.0f32,
        y: 0.0,
        z: 0.0,
    };
    let normal = mint::Vector3 {
        x: 0.0f32,
        y: 0.0,
        z: 1.0,
    };
    let centre = mint::Vector3 {
        x: 3.0f32,
        y: 1.0,
        z: 0.5,
    };
    let (cap, frame) = Cap::from_sphere(point.into(), normal.into(), centre.into(), 1.0)?;
    let map = ParallelMap::new(cap);
    let sample = map.sample([0.25, 0.75]).expect("the light is visible");
    // Back into the renderer's type, for its shadow ray.
    let world: mint::Vector3<f32> = sample.world_direction(&frame).into();
    let again: Vec3<f32> = world.into();
    assert_eq!(again, sample.world_direction(&frame));
    println!(
        "shadow ray ({:.4}, {:.4}, {:.4}), weight F = {:.5}",
        world.x,
        world.y,
        world.z,
        map.weight(sample.direction)
    );
    Ok(())
}
