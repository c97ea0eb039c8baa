//! The FROG flexure use cases end to end: simulated torsion data written as CSV, read
//! back, fitted and checked against the reference flexure as the thesis checks its model.

use graspkit::frog::{
    FlexureDataRequest, FlexureFitRequest, MaxwellModel, flexure_data, flexure_fit, read_record,
    write_record,
};

#[test]
fn noise_free_data_round_trip_through_csv_and_fit_the_reference() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("chirp.csv");
    let record = flexure_data(&FlexureDataRequest {
        noise: 0.0,
        ..FlexureDataRequest::default()
    })
    .unwrap();
    write_record(&record, &path).unwrap();
    let back = read_record(&path).unwrap();
    assert_eq!(back.angle.len(), record.angle.len());
    let report = flexure_fit(
        &back,
        &FlexureFitRequest {
            reference: Some(MaxwellModel::frog_reference()),
            ..FlexureFitRequest::default()
        },
    )
    .unwrap();
    let c = report.reference.as_ref().unwrap();
    assert!(
        c.pole_error.unwrap() < 0.10 && c.zero_error.unwrap() < 0.10,
        "{c:?}"
    );
    assert!(c.step.mse < 1e-12 && c.step.peak_error.abs() < 1e-3);
    assert!((report.relaxation - c.relaxation).abs() < 1e-3);
    // The relaxation curve starts at 1 and falls to the 500 s figure.
    assert_eq!(report.relaxation_curve[0], (0.0, 1.0));
    let last = report.relaxation_curve.last().unwrap();
    assert!(last.0 == 500.0 && (last.1 - report.relaxation).abs() < 1e-3);
    assert!(report.relaxation_curve.windows(2).all(|w| w[1].1 <= w[0].1));
    // The thesis's ≈ +120 % soft-grasp force increase at ε = 0.1 N for a contact 22.5 mm
    // from the flexure (the middle of a 45 mm link, for which the reference flexure was
    // chosen); the built-in FROG's 38 mm link (contact at 19 mm, the default) gets more.
    let thesis_link = flexure_fit(
        &back,
        &FlexureFitRequest {
            contact_distance: 0.0225,
            ..FlexureFitRequest::default()
        },
    )
    .unwrap();
    let at_45mm = thesis_link.soft_force_increase;
    assert!((at_45mm - 1.2).abs() < 0.1, "{at_45mm}");
    assert!((report.soft_force_increase - at_45mm * 0.0225 / 0.019).abs() < 1e-9);
    // The same data with a margin ε twice as large: half the relative increase.
    let doubled = flexure_fit(
        &back,
        &FlexureFitRequest {
            epsilon: 0.2,
            ..FlexureFitRequest::default()
        },
    )
    .unwrap();
    assert!((doubled.soft_force_increase * 2.0 - report.soft_force_increase).abs() < 1e-9);
}

#[test]
fn bad_requests_are_bad_input() {
    let record = flexure_data(&FlexureDataRequest {
        noise: 0.0,
        chirp: graspkit::frog::ChirpSpec {
            duration: 60.0,
            ..Default::default()
        },
        ..FlexureDataRequest::default()
    })
    .unwrap();
    for req in [
        FlexureFitRequest {
            epsilon: 0.0,
            ..Default::default()
        },
        FlexureFitRequest {
            epsilon: f64::NAN,
            ..Default::default()
        },
        FlexureFitRequest {
            contact_distance: -1.0,
            ..Default::default()
        },
        FlexureFitRequest {
            fit: graspkit::frog::FitOptions {
                order: 13,
                ..Default::default()
            },
            ..Default::default()
        },
    ] {
        let e = flexure_fit(&record, &req).unwrap_err();
        assert_eq!(e.kind(), graspkit::ErrorKind::BadInput, "{e}");
    }
    for noise in [-1.0, f64::INFINITY] {
        let e = flexure_data(&FlexureDataRequest {
            noise,
            ..Default::default()
        })
        .unwrap_err();
        assert_eq!(e.kind(), graspkit::ErrorKind::BadInput);
    }
}
