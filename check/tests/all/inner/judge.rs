use check::judge::*;

#[test]
fn sidaks_threshold() {
    // One two-sided test at 5%: 1.96.
    assert!((sidak(1, 0.05) - 1.959_96).abs() < 1e-3);
    assert!(sidak(1000, 0.002) > sidak(10, 0.002));
}
