//! `halfway::value`, the one reader of the values users give inputs: what each kind takes.

use halfway::value::{Kind, Scalar};

#[test]
fn each_kind_takes_its_values_and_refuses_the_rest() {
    let read = |text: &str, kind| Scalar::parse(text).unwrap().read_as(kind);
    assert_eq!(read("2147483647", Kind::Int), Ok(2147483647.0));
    assert_eq!(read("-2147483648", Kind::Int), Ok(-2147483648.0));
    assert_eq!(read("4294967295", Kind::Uint), Ok(4294967295.0));
    assert_eq!(read("3.0", Kind::Int), Ok(3.0));
    assert_eq!(read("7", Kind::Float), Ok(7.0));
    assert_eq!(read("1e3", Kind::Float), Ok(1000.0));
    assert_eq!(read("true", Kind::Bool), Ok(1.0));
    assert_eq!(read("0", Kind::Bool), Ok(0.0));
    let refused = [
        (
            "2147483648",
            Kind::Int,
            "an int takes a whole number from -2147483648 to 2147483647, not 2147483648",
        ),
        ("-2147483649", Kind::Int, "from -2147483648 to 2147483647"),
        (
            "99999999999999999999",
            Kind::Int,
            "from -2147483648 to 2147483647",
        ),
        (
            "-1",
            Kind::Uint,
            "a uint takes a whole number from 0 to 4294967295, not -1",
        ),
        ("4294967296", Kind::Uint, "from 0 to 4294967295"),
        ("1.5", Kind::Int, "an int takes a whole number, not 1.5"),
        ("true", Kind::Float, "a float takes a number, not true"),
        ("false", Kind::Int, "an int takes a number, not false"),
        ("2", Kind::Bool, "a bool takes true or false, not 2"),
        ("inf", Kind::Float, "a float takes a finite number, not inf"),
        ("NaN", Kind::Float, "a float takes a finite number"),
    ];
    for (text, kind, message) in refused {
        let why = read(text, kind).unwrap_err();
        assert!(why.contains(message), "{text} as {kind:?}: {why}");
    }
    assert!(Scalar::parse("zero")
        .unwrap_err()
        .contains("`zero` is not a number"));
}
