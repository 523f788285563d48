//! Observables on small patterns computed by hand, and their invariance under the four
//! flow directions.

use pfsph_analysis::clusters::defending_clusters;
use pfsph_analysis::observables::{
    breakthrough, finger_count, front, inlet_connected_invader, interface, saturation,
    saturation_profile,
};
use pfsph_analysis::{AnalysisOptions, Cell, FlowDirection, LabelledGrid, analyze};

/// Rows top first: `I` invading, `.` defending, `#` solid.
fn grid(rows: &[&str], cell: f64, flow: FlowDirection) -> LabelledGrid {
    LabelledGrid::from_rows(rows, cell, flow).unwrap()
}

const PATTERN: [&str; 4] = ["II.#..", "III...", "I.....", "IIIII."];

#[test]
fn saturation_overall_and_profile() {
    let g = grid(&PATTERN, 0.5, FlowDirection::PlusX);
    assert!((saturation(&g).unwrap() - 11.0 / 23.0).abs() < 1e-12);
    let p = saturation_profile(&g, 2).unwrap();
    assert_eq!(p.positions, vec![0.5, 1.5, 2.5]);
    let s: Vec<f64> = p.saturation.iter().map(|x| x.unwrap()).collect();
    let want = [7.0 / 8.0, 3.0 / 7.0, 1.0 / 8.0];
    for (a, b) in s.iter().zip(want) {
        assert!((a - b).abs() < 1e-12, "{s:?}");
    }
    assert!(saturation_profile(&g, 0).is_err());
}

#[test]
fn front_position_width_roughness() {
    let g = grid(&PATTERN, 0.5, FlowDirection::PlusX);
    let f = front(&g).unwrap();
    // Heights (cells) per transverse line, bottom to top: 5, 1, 3, 2.
    assert_eq!(f.lines, 4);
    assert!((f.mean_position - 2.75 * 0.5).abs() < 1e-12);
    assert!((f.leading_position - 2.5).abs() < 1e-12);
    assert!((f.trailing_position - 0.5).abs() < 1e-12);
    assert!((f.width - 2.1875f64.sqrt() * 0.5).abs() < 1e-12);
    assert!((f.extent - 2.0).abs() < 1e-12);
    assert!((f.roughness - 7f64.sqrt() * 0.5).abs() < 1e-12);
    assert!((f.domain_length - 3.0).abs() < 1e-12);
    assert!((f.width_over_leading - 2.1875f64.sqrt() / 5.0).abs() < 1e-12);
    assert!(!breakthrough(&g).unwrap());
}

#[test]
fn trapped_throat_pockets_lie_behind_the_front() {
    // Two channels invaded to the outlet; the row of grains between them holds pore cells
    // only in two throats, whose defending fluid is enclosed (8-connected, no path to the
    // outlet line): the front is flat across that row too.
    let g = grid(&["IIIIII", "#.##.#", "IIIIII"], 1.0, FlowDirection::PlusX);
    let f = front(&g).unwrap();
    // Heights 6, 5, 6 (the grain row's furthest invaded-zone cell is its second throat).
    assert_eq!(f.lines, 3);
    assert!((f.mean_position - 17.0 / 3.0).abs() < 1e-12);
    assert!((f.width - (2.0f64 / 9.0).sqrt()).abs() < 1e-12);
    assert!((f.trailing_position - 5.0).abs() < 1e-12);
    // The same pattern measured on the invader alone would read h = 0 on the grain row
    // (w / max h = 0.47); with the pockets behind the front it is 0.079.
    assert!(f.width_over_leading < 0.08, "{f:?}");
    // A throat whose fluid still reaches the outlet is ahead of the front: here the second
    // throat opens onto the outlet line, so only the first one is behind it (h = 2).
    let g = grid(&["IIIIII", "#.##..", "IIIII."], 1.0, FlowDirection::PlusX);
    let f = front(&g).unwrap();
    assert!((f.trailing_position - 2.0).abs() < 1e-12, "{f:?}");
    assert!((f.leading_position - 6.0).abs() < 1e-12, "{f:?}");
}

#[test]
fn fingers_skip_grains_and_count_defending_gaps() {
    let g = grid(&PATTERN, 0.5, FlowDirection::PlusX);
    let s = finger_count(&g, None).unwrap();
    // Section midway to the tip (a = 2): I . I . → 2 fingers.
    assert_eq!(s.count, 2);
    assert!((s.section_position - 1.25).abs() < 1e-12);
    assert!((s.mean_count - 1.4).abs() < 1e-12);
    assert_eq!(s.max_count, 2);
    // A grain between two invaded pores does not split a finger; defending fluid does.
    let g = grid(&["III", "#..", "III"], 1.0, FlowDirection::PlusX);
    assert_eq!(finger_count(&g, Some(0.5)).unwrap().count, 1);
    let g = grid(&["III", "...", "III"], 1.0, FlowDirection::PlusX);
    assert_eq!(finger_count(&g, Some(0.5)).unwrap().count, 2);
    assert!(finger_count(&g, Some(10.0)).is_err());
}

#[test]
fn interface_length_counts_invading_defending_edges() {
    let g = grid(&PATTERN, 0.5, FlowDirection::PlusX);
    let i = interface(&g);
    assert_eq!(i.edges, 11);
    assert!((i.length - 5.5).abs() < 1e-12);
    assert!((i.per_invaded_cell.unwrap() - 1.0).abs() < 1e-12);
    assert!((i.per_invaded_area.unwrap() - 2.0).abs() < 1e-12);
}

#[test]
fn breakthrough_needs_an_inlet_connected_path() {
    // The right-hand blob touches the outlet but not the inlet cluster.
    let g = grid(&["II..II", "I...II"], 1.0, FlowDirection::PlusX);
    assert!(!breakthrough(&g).unwrap());
    let conn = inlet_connected_invader(&g);
    assert_eq!(conn.iter().filter(|&&b| b).count(), 3);
    let g = grid(&["IIIIII", "I....."], 1.0, FlowDirection::PlusX);
    assert!(breakthrough(&g).unwrap());
    // A solid frame at the inlet and outlet: the inlet/outlet lines move inwards.
    let g = grid(&["#IIII#", "#I...#"], 1.0, FlowDirection::PlusX);
    assert!(breakthrough(&g).unwrap());
}

/// Mirror/transposition of a grid so that the same physical pattern is seen with another
/// flow direction.
fn reorient(g: &LabelledGrid, flow: FlowDirection) -> LabelledGrid {
    let (nx, ny) = (g.nx(), g.ny());
    let at = |a: usize, t: usize| g.get(a, t).unwrap();
    let (w, h) = match flow {
        FlowDirection::PlusX | FlowDirection::MinusX => (nx, ny),
        _ => (ny, nx),
    };
    let mut c = vec![Cell::Solid; w * h];
    for j in 0..h {
        for i in 0..w {
            c[j * w + i] = match flow {
                FlowDirection::PlusX => at(i, j),
                FlowDirection::MinusX => at(nx - 1 - i, j),
                FlowDirection::PlusY => at(j, i),
                FlowDirection::MinusY => at(nx - 1 - j, i),
            };
        }
    }
    LabelledGrid::from_cells(w, h, c, [0.0; 2], g.cell_size(), flow).unwrap()
}

#[test]
fn every_flow_direction_gives_the_same_numbers() {
    let base = grid(
        &["II.#....", "III..I..", "I...III.", "IIIII.I.", "I.I....."],
        1e-4,
        FlowDirection::PlusX,
    );
    let r0 = analyze(&base, &AnalysisOptions::default()).unwrap();
    for flow in [
        FlowDirection::MinusX,
        FlowDirection::PlusY,
        FlowDirection::MinusY,
    ] {
        let g = reorient(&base, flow);
        let r = analyze(&g, &AnalysisOptions::default()).unwrap();
        assert_eq!(r.saturation, r0.saturation, "{flow}");
        assert_eq!(r.front, r0.front, "{flow}");
        assert_eq!(r.finger_stats, r0.finger_stats, "{flow}");
        assert_eq!(r.interface, r0.interface, "{flow}");
        assert_eq!(r.trapping, r0.trapping, "{flow}");
        assert_eq!(r.saturation_profile, r0.saturation_profile, "{flow}");
        assert_eq!(r.breakthrough, r0.breakthrough, "{flow}");
    }
}

#[test]
fn trapped_fractions_by_hand() {
    // Two enclosed pockets (1 and 3 cells) behind the front; 8-connected defender.
    let g = grid(
        &["IIIII...", "I.I.I...", "IIIII...", "I...I...", "IIIII..."],
        1.0,
        FlowDirection::PlusX,
    );
    let t = defending_clusters(&g).unwrap();
    assert_eq!(t.trapped_sizes, vec![3, 1, 1]);
    assert_eq!(t.pore_cells, 40);
    assert!((t.trapped_fraction - 5.0 / 40.0).abs() < 1e-12);
    assert!(
        (t.trapped_fraction_of_defending.unwrap() - 5.0 / t.defending_cells as f64).abs() < 1e-12
    );
    assert_eq!(t.connected_clusters, 1);
    let r = analyze(&g, &AnalysisOptions::default()).unwrap();
    assert_eq!(r.trapped_fraction, t.trapped_fraction);
}

#[test]
fn analysis_of_a_grid_without_pores_is_an_error() {
    let g = grid(&["###", "###"], 1.0, FlowDirection::PlusX);
    assert!(analyze(&g, &AnalysisOptions::default()).is_err());
    // Nothing invaded is not an error: zero saturation, no fractal dimension.
    let g = grid(&["....", "...."], 1.0, FlowDirection::PlusX);
    let r = analyze(&g, &AnalysisOptions::default()).unwrap();
    assert_eq!(r.saturation, 0.0);
    assert!(r.fractal_dimension.is_none() && r.fractal_estimator.is_none());
}
