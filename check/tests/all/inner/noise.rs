use check::noise::*;

#[test]
fn counts_are_rounded_as_people_say_them() {
    assert_eq!(round_nicely(0.4), 1);
    assert_eq!(round_nicely(7.4), 7);
    assert_eq!(round_nicely(98.7), 99);
    assert_eq!(round_nicely(1234.0), 1200);
}
