use super::*;

fn problem(text: &str) -> (usize, usize, Problem) {
    match from_str(text, "m.csv").unwrap_err() {
        MeasuredError::At {
            line,
            column,
            problem,
            ..
        } => (line, column, problem),
        e => panic!("not a text error: {e}"),
    }
}

#[test]
fn a_full_file_reads_with_comments_phase_and_sd() {
    let text = "\u{feff}# source: made up\r\n\n frequency_hz , modulus_kg,phase_deg,sd_kg\r\n0.5,52.1,-1.2,0.8\n# mid\n1,53,-3,0.9\n";
    let set = from_str(text, "a.csv").unwrap();
    assert_eq!(set.path, PathBuf::from("a.csv"));
    assert_eq!(set.quantity, MeasuredQuantity::ApparentMass);
    assert_eq!(set.comments, ["source: made up", "mid"]);
    assert_eq!(
        set.points,
        [
            MeasuredPoint {
                frequency_hz: 0.5,
                modulus: 52.1,
                phase_deg: Some(-1.2),
                sd: Some(0.8),
                weight: None,
                sd_phase_deg: None
            },
            MeasuredPoint {
                frequency_hz: 1.0,
                modulus: 53.0,
                phase_deg: Some(-3.0),
                sd: Some(0.9),
                weight: None,
                sd_phase_deg: None
            },
        ]
    );
    assert!(set.has_phase());
}

#[test]
fn every_unit_names_its_quantity_and_frf_csv_reads_back() {
    for (unit, q) in [
        ("kg", MeasuredQuantity::ApparentMass),
        ("1", MeasuredQuantity::Transmissibility),
        ("ratio", MeasuredQuantity::Transmissibility),
        ("N*s/m", MeasuredQuantity::Impedance),
        ("N_s_per_m", MeasuredQuantity::Impedance),
    ] {
        for prefix in ["modulus", "magnitude"] {
            let set = from_str(&format!("frequency_hz,{prefix}_{unit}\n1,2\n"), "x").unwrap();
            assert_eq!(set.quantity, q);
            assert!(!set.has_phase());
        }
    }
    // What `frf --csv` writes for a transmissibility.
    let set = from_str("frequency_hz,magnitude_ratio,phase_deg\n1,1.01,-0.5\n", "t").unwrap();
    assert_eq!(set.quantity, MeasuredQuantity::Transmissibility);
    let w = from_str("frequency_hz,modulus_1,weight\n1,1,0\n2,1,3\n", "w").unwrap();
    assert_eq!(w.points[1].weight, Some(3.0));
    let sd = from_str("frequency_hz,modulus_1,sd_ratio\n1,1,0.1\n", "s").unwrap();
    assert_eq!(sd.points[0].sd, Some(0.1));
}

#[test]
fn an_empty_file_or_only_comments_is_refused() {
    assert_eq!(problem("").2, Problem::Empty);
    assert_eq!(problem("# a\n\n# b\n"), (3, 1, Problem::Empty));
}

#[test]
fn a_header_without_data_is_refused() {
    assert_eq!(
        problem("frequency_hz,modulus_kg\n# none\n"),
        (2, 1, Problem::NoPoints)
    );
}

#[test]
fn header_mistakes_are_named_at_their_column() {
    assert_eq!(
        problem("freq,modulus_kg\n"),
        (1, 1, Problem::FirstColumn("freq".into()))
    );
    assert_eq!(
        problem("frequency_hz\n1\n").2,
        Problem::MissingModulus(None)
    );
    assert_eq!(
        problem("frequency_hz,phase_deg\n"),
        (1, 14, Problem::MissingModulus(Some("phase_deg".into())))
    );
    assert_eq!(
        problem("frequency_hz,modulus_lb\n"),
        (
            1,
            14,
            Problem::UnknownUnit {
                column: "modulus_lb".into(),
                unit: "lb".into()
            }
        )
    );
    let known = |sd: &str| {
        vec![
            "phase_deg".to_string(),
            sd.to_string(),
            "weight".to_string(),
            "sd_phase_deg".to_string(),
        ]
    };
    assert_eq!(
        problem("frequency_hz,modulus_kg,coherence\n"),
        (
            1,
            25,
            Problem::UnknownColumn {
                name: "coherence".into(),
                known: known("sd_kg")
            }
        )
    );
    let (_, _, p) = problem("frequency_hz,modulus_N*s/m,phase\n");
    assert_eq!(
        p.to_string(),
        "unknown column `phase` (did you mean `phase_deg`?); the columns after \
         `frequency_hz` and the modulus are: phase_deg, sd_N*s/m, weight, sd_phase_deg"
    );
    assert_eq!(
        problem("frequency_hz,modulus_kg,phase_deg,phase_deg\n").2,
        Problem::DuplicateColumn("phase_deg".into())
    );
    assert_eq!(
        problem("frequency_hz,modulus_kg,sd_kg,weight\n").2,
        Problem::DuplicateColumn("weight".into())
    );
    assert_eq!(
        problem("frequency_hz,modulus_kg,sd_1\n").2,
        Problem::SdUnit {
            column: "sd_1".into(),
            found: MeasuredQuantity::Transmissibility,
            expected: MeasuredQuantity::ApparentMass
        }
    );
    assert_eq!(
        problem("frequency_hz,modulus_kg,sd_g\n").2,
        Problem::UnknownUnit {
            column: "sd_g".into(),
            unit: "g".into()
        }
    );
}

#[test]
fn semicolons_between_fields_are_named_as_such() {
    let (line, column, p) = problem("# export\nfrequency_hz;modulus_kg\n0,5;52,1\n");
    assert_eq!((line, column, p.clone()), (2, 13, Problem::Semicolons));
    assert_eq!(
        p.to_string(),
        "this file seems to use ';' between fields; humanvib reads comma-separated values \
         (with '.' as the decimal point)"
    );
    // In a data line under a comma-separated header too.
    assert_eq!(
        problem("frequency_hz,modulus_kg\n1,52\n2;53\n"),
        (3, 2, Problem::Semicolons)
    );
}

#[test]
fn data_mistakes_are_named_at_their_line_and_column() {
    let h = "frequency_hz,modulus_kg,phase_deg,sd_kg\n";
    assert_eq!(
        problem(&format!("{h}1,2,3\n")),
        (
            2,
            1,
            Problem::FieldCount {
                expected: 4,
                found: 3
            }
        )
    );
    assert_eq!(
        problem(&format!("{h}1,2,3,4,5\n")).1,
        9,
        "the first extra field"
    );
    assert_eq!(
        problem(&format!("{h}1,x,3,4\n")),
        (
            2,
            3,
            Problem::NotANumber {
                column: "modulus_kg".into(),
                text: "x".into()
            }
        )
    );
    assert_eq!(
        problem(&format!("{h}1,2,NaN,4\n")),
        (
            2,
            5,
            Problem::NotFinite {
                column: "phase_deg".into(),
                text: "NaN".into()
            }
        )
    );
    assert_eq!(
        problem(&format!("{h}1,inf,3,4\n")).2,
        Problem::NotFinite {
            column: "modulus_kg".into(),
            text: "inf".into()
        }
    );
    assert_eq!(
        problem(&format!("{h}1,-2,3,4\n")).2,
        Problem::Negative {
            column: "modulus_kg".into(),
            text: "-2".into()
        }
    );
    assert_eq!(
        problem(&format!("{h}0,2,3,4\n")).2,
        Problem::NotPositive {
            column: "frequency_hz".into(),
            text: "0".into()
        }
    );
    assert_eq!(
        problem(&format!("{h}-1,2,3,4\n")).2,
        Problem::NotPositive {
            column: "frequency_hz".into(),
            text: "-1".into()
        }
    );
    assert_eq!(
        problem(&format!("{h}1,2,3,0\n")).2,
        Problem::NotPositive {
            column: "sd_kg".into(),
            text: "0".into()
        }
    );
    assert_eq!(
        problem("frequency_hz,modulus_kg,weight\n1,2,-1\n").2,
        Problem::Negative {
            column: "weight".into(),
            text: "-1".into()
        }
    );
    assert_eq!(
        problem("frequency_hz,modulus_kg,weight\n1,2,0\n2,2,0\n").2,
        Problem::AllWeightsZero
    );
}

#[test]
fn frequencies_must_increase_strictly() {
    let h = "frequency_hz,modulus_1\n";
    assert_eq!(
        problem(&format!("{h}1,1\n2,1\n2,1\n")),
        (
            4,
            1,
            Problem::NotIncreasing {
                previous: 2.0,
                found: 2.0
            }
        )
    );
    assert_eq!(
        problem(&format!("{h}3,1\n2,1\n")).2,
        Problem::NotIncreasing {
            previous: 3.0,
            found: 2.0
        }
    );
}

#[test]
fn the_message_names_file_line_and_column() {
    let e = from_str("frequency_hz,modulus_kg\n1,  z\n", "data/am.csv").unwrap_err();
    assert_eq!(
        e.to_string(),
        "data/am.csv:2:5: modulus_kg `z` is not a number"
    );
}

#[test]
fn a_missing_file_and_a_file_over_the_cap_are_refused_by_name() {
    let e = from_path("no/such/measured.csv").unwrap_err();
    assert!(matches!(e, MeasuredError::Read { .. }));
    let io = std::error::Error::source(&e)
        .and_then(|s| s.downcast_ref::<std::io::Error>())
        .expect("an io::Error as the source");
    assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
    assert!(e.to_string().contains("no/such/measured.csv"), "{e}");
    #[cfg(unix)]
    {
        let e = from_path("/dev/zero").unwrap_err();
        assert_eq!(
            e.to_string(),
            "cannot read measured data `/dev/zero`: larger than the 16 MiB a measured-data file may be"
        );
        let io = std::error::Error::source(&e)
            .and_then(|s| s.downcast_ref::<std::io::Error>())
            .expect("an io::Error as the source");
        assert_eq!(io.kind(), std::io::ErrorKind::FileTooLarge);
    }
    let dir = std::env::temp_dir().join(format!("humanvib-measured-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("am.csv");
    std::fs::write(&path, "frequency_hz,modulus_kg\n1,2\n").unwrap();
    assert_eq!(from_path(&path).unwrap().path, path);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_phase_standard_deviation_is_read_with_a_phase_only() {
    let set = from_str(
        "frequency_hz,modulus_kg,phase_deg,sd_phase_deg,sd_kg\n2,60,-5,1.5,0.8\n",
        "am.csv",
    )
    .unwrap();
    assert_eq!(set.points[0].sd_phase_deg, Some(1.5));
    assert_eq!(set.points[0].sd, Some(0.8));
    let e = from_str("frequency_hz,modulus_kg,sd_phase_deg\n2,60,1\n", "am.csv").unwrap_err();
    assert_eq!(e.problem(), Some(&Problem::SdPhaseWithoutPhase));
    assert!(e.to_string().starts_with("am.csv:1:25: "), "{e}");
    let e = from_str(
        "frequency_hz,modulus_kg,phase_deg,sd_phase_deg\n2,60,-5,0\n",
        "am.csv",
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "am.csv:2:9: sd_phase_deg 0 must be positive");
}
