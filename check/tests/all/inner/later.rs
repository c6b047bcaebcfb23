use check::later::*;
use common::editions::Edition;
use common::editions::stage::find;

#[test]
fn the_acne_images_are_one_picture_and_image_9_their_fix() {
    let seven = find(Edition::V4, 7).unwrap();
    assert_eq!(names(&same_picture(seven)), "v4's Image 8");
    let fixed = acne_twins(seven);
    assert_eq!(names(&fixed), "v4's Image 9");
    assert_eq!(names(&acne_twins(fixed[0])), "v4's Images 7 and 8");
}

#[test]
fn a_sample_count_is_said_in_the_editions_words() {
    let cover = find(Edition::V4, 23).unwrap();
    let text = samples_text(cover, 10, 500);
    assert!(text.contains("noisier"), "{text}");
    assert!(
        text.contains("v4's listing for its Image 23 sets samples_per_pixel = 500 (v4, 8.2 Generating Pixels with Multiple Samples)"),
        "{text}"
    );
}

#[test]
fn the_hollow_glass_of_both_editions_is_one_picture() {
    let v3 = find(Edition::V3, 16).unwrap();
    assert_eq!(names(&same_picture(v3)), "v4's Image 18");
    // The metal images differ in their fuzz: no twin.
    assert!(same_picture(find(Edition::V4, 14).unwrap()).is_empty());
}
