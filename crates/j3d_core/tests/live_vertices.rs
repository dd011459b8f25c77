//! `Budget::live_vertices`: the vertices of every geometry alive, together. Alone in its
//! test binary, since the count and the global budget are the process's.

use j3d_core::*;

#[test]
fn geometry_alive_together_is_bounded_and_given_back_when_dropped() {
    Budget::set_global(Budget {
        live_vertices: 1000,
        ..Budget::DEFAULT
    });
    assert_eq!(VertexReservation::live(), 0);
    let a = TriangleArray::new(600, GeometryArray::COORDINATES).unwrap();
    assert_eq!(VertexReservation::live(), 600);
    // Each within the limit of one geometry, not together.
    let Err(e) = TriangleArray::new(600, GeometryArray::COORDINATES) else {
        panic!("accepted")
    };
    assert_eq!(
        e.to_string(),
        "resource limit: a GeometryArray needs 600 vertices, but the geometry alive already holds 600 of the 1000 all geometry may hold together (Budget::live_vertices)"
    );
    assert_eq!(VertexReservation::live(), 600, "a refusal reserves nothing");
    // An indexed array reserves its vertices and its index entries.
    let b = IndexedTriangleArray::new(300, GeometryArray::COORDINATES, 99).unwrap();
    assert_eq!(VertexReservation::live(), 999);
    // A second handle to the same geometry holds no more.
    let b2 = b.clone();
    assert_eq!(VertexReservation::live(), 999);
    drop(a);
    assert_eq!(VertexReservation::live(), 399);
    drop(b);
    assert_eq!(VertexReservation::live(), 399);
    drop(b2);
    assert_eq!(VertexReservation::live(), 0);
    assert!(TriangleArray::new(999, GeometryArray::COORDINATES).is_ok());
    assert_eq!(VertexReservation::live(), 0, "dropped at once");
}
