//! The tuner's logic on constructed figures (`halfway_run::tune`): what it rejects, which
//! survivor wins, which combinations it draws, and how the stress check reads a probe. No
//! GPU and no timing: the decisions are plain functions of the numbers.

use halfway::variant::Variant;
use halfway_run::stress::Record;
use halfway_run::tune::choose::{self, StressFinding, Tried};
use halfway_run::tune::space;
use halfway_run::tune::stress_check::{self, Probed};

fn tried(variant: &str, ratio: Option<f64>, rejected: Option<&str>) -> Tried {
    Tried {
        variant: variant.into(),
        scene_max_lsb: Some(0),
        scene_reference_lsb: Some(0),
        scene_nonfinite: Some(0),
        stress: None,
        ratio,
        rejected: rejected.map(str::to_owned),
    }
}

#[test]
fn tune_winner_is_the_fastest_survivor() {
    let list = [
        tried("exp2", Some(1.9), None),
        // Faster, but rejected: never the winner.
        tried("schlick", Some(1.1), Some("144 LSB")),
        tried("squaring", Some(1.6), None),
        // Not timed, or timed as NaN: never the winner.
        tried("rsqrt", None, None),
        tried("stable", Some(f64::NAN), None),
        // A tie goes to the first listed.
        tried("squaring+rsqrt", Some(1.6), None),
    ];
    assert_eq!(choose::winner(&list), Some(2));
    assert_eq!(choose::winner(&list[..2]), Some(0));
    assert_eq!(
        choose::winner(&[tried("schlick", Some(1.0), Some("x"))]),
        None
    );
}

#[test]
fn tune_verdicts_hold_the_budget_exactly() {
    assert_eq!(choose::scene_verdict(1, 0, 1), None);
    assert!(choose::scene_verdict(2, 0, 1).unwrap().contains("2 LSB"));
    assert!(choose::scene_verdict(0, 3, 4)
        .unwrap()
        .contains("3 NaN/Inf"));
    let finding = |max_lsb, new_nonfinite| StressFinding {
        records: 10,
        in_range: 8,
        max_lsb,
        worst: Some("grazing".into()),
        new_nonfinite,
        first_nonfinite: (new_nonfinite > 0).then(|| "L = -V".to_owned()),
    };
    assert_eq!(choose::stress_verdict(&finding(0, 0), 0), None);
    assert!(choose::stress_verdict(&finding(1, 0), 0)
        .unwrap()
        .contains("grazing"));
    assert!(choose::stress_verdict(&finding(0, 1), 4)
        .unwrap()
        .contains("L = -V"));
}

#[test]
fn tune_combinations_take_one_choice_per_axis_and_only_valid_ones() {
    let pick = |names: &[&str]| -> Vec<_> {
        space::searched()
            .into_iter()
            .filter(|c| names.contains(&c.name))
            .collect()
    };
    // exp2 and squaring share an axis: never together. stable and rsqrt: Variant::check
    // refuses them together.
    let (combos, cut) = space::combinations(&pick(&["exp2", "squaring", "rsqrt", "stable"]), 100);
    let names: Vec<String> = combos.iter().map(Variant::name).collect();
    assert!(!cut);
    assert_eq!(
        names,
        [
            "exp2+rsqrt",
            "squaring+rsqrt",
            "exp2+stable",
            "squaring+stable"
        ],
        "{names:?}"
    );
    let (combos, cut) = space::combinations(&pick(&["exp2", "squaring", "rsqrt", "stable"]), 3);
    assert_eq!((combos.len(), cut), (3, true));
    // The choices the tuner cannot vouch for are not searched.
    for (name, _) in space::NOT_SEARCHED {
        assert!(space::searched().iter().all(|c| c.name != *name), "{name}");
    }
}

fn record(what: &str) -> Record {
    Record {
        region: "test",
        what: what.into(),
        light: Default::default(),
        material: Default::default(),
        inputs: halfway_run::reference::ShadingInputs {
            normal_interp: [0.0, 0.0, 1.0],
            vert_pos: [0.0, 0.0, -2.0],
        },
    }
}

#[test]
fn tune_stress_check_holds_candidates_to_the_canonical_program_where_it_is_right() {
    let records: Vec<Record> = ["a", "b", "c", "d"].into_iter().map(record).collect();
    let grey = |v: f64| [v, v, v];
    let canonical = Probed {
        // d: the canonical GPU result is 10 codes off its own reference, so d is out of range.
        gpu: vec![grey(0.5), grey(0.2), grey(f64::NAN), grey(0.5)],
        f64: vec![grey(0.5), grey(0.2), grey(0.3), grey(0.5 + 10.0 / 255.0)],
    };
    let candidate = Probed {
        // a: 2 codes off; b: NaN where the canonical is finite; c, d: out of range.
        gpu: vec![
            grey(0.5 + 2.0 / 255.0),
            grey(f64::NAN),
            grey(f64::INFINITY),
            grey(0.0),
        ],
        f64: vec![grey(0.5); 4],
    };
    let finding = stress_check::compare(&candidate, &canonical, &records);
    assert_eq!(finding.records, 4);
    assert_eq!(finding.in_range, 1, "{finding:?}");
    assert_eq!(finding.max_lsb, 2);
    assert_eq!(finding.worst.as_deref(), Some("a"));
    assert_eq!(finding.new_nonfinite, 1);
    assert_eq!(finding.first_nonfinite.as_deref(), Some("b"));
}
