//! Beyond the book (chapters 7 to 11's mistakes): the `--bug NAME` and `--fix NAME` flags,
//! which show a mistake of the bug museum (or its correction) in the chapter that teaches it.
//!
//! `BugArgs<7>` accepts only chapter 7's mistakes: any other name is refused in one line that
//! names the flag, the value and the names allowed, with exit status 2 (through `cli::parse`).

use crate::book::image::Gamma;
use crate::museum::bug::{Bug, Exhibit};
use clap::builder::PossibleValue;
use clap::{Arg, ArgMatches, Args, Command, FromArgMatches, ValueEnum};

/// The bug-museum flags of chapter `CHAPTER`: at most one of `--bug NAME` (the mistake) and
/// `--fix NAME` (its correction), each limited to the mistakes that chapter teaches.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BugArgs<const CHAPTER: u32> {
    /// The exhibit asked for, if any.
    pub exhibit: Option<Exhibit>,
}

impl<const CHAPTER: u32> BugArgs<CHAPTER> {
    /// The mistakes chapter `CHAPTER` teaches, in the museum's order.
    pub fn taught() -> impl Iterator<Item = Bug> {
        Bug::ALL.into_iter().filter(|b| b.chapter() == CHAPTER)
    }

    /// The gamma to write the image with: the exhibit's, else the book's gamma 2.
    #[must_use]
    pub fn gamma(&self) -> Gamma {
        self.exhibit.map_or(Gamma::Two, Exhibit::gamma)
    }

    /// Parses one `--bug`/`--fix` value; the error is the rest of clap's one-line message.
    fn parse(value: &str) -> Result<Bug, String> {
        let allowed = Self::taught().map(name).collect::<Vec<_>>().join(", ");
        match Bug::from_str(value, false) {
            Ok(bug) if bug.chapter() == CHAPTER => Ok(bug),
            Ok(bug) => Err(format!(
                "chapter {CHAPTER} shows {allowed}; {value} is chapter {}'s",
                bug.chapter()
            )),
            Err(_) => Err(format!(
                "no such mistake; chapter {CHAPTER} shows {allowed}"
            )),
        }
    }
}

/// A mistake's name on the command line (`cos3-diffuse`).
#[must_use]
pub fn name(bug: Bug) -> String {
    bug.to_possible_value()
        .as_ref()
        .map_or_else(String::new, |v: &PossibleValue| v.get_name().to_owned())
}

impl<const CHAPTER: u32> Args for BugArgs<CHAPTER> {
    fn augment_args(cmd: Command) -> Command {
        let names = Self::taught().map(name).collect::<Vec<_>>().join(", ");
        let flag = |id: &'static str, what: &str| {
            Arg::new(id)
                .long(id)
                .value_name("NAME")
                .value_parser(Self::parse)
                .help(format!("{what} ({names}); see the README's bug museum"))
        };
        cmd.arg(flag("bug", "Show one of the chapter's classic mistakes"))
            .arg(flag("fix", "Show the correction of one of them").conflicts_with("bug"))
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl<const CHAPTER: u32> FromArgMatches for BugArgs<CHAPTER> {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let bug = matches.get_one::<Bug>("bug").map(|b| b.shown());
        let fix = matches.get_one::<Bug>("fix").map(|b| b.fixed());
        Ok(BugArgs {
            exhibit: bug.or(fix),
        })
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser, Debug)]
    struct Seven {
        #[command(flatten)]
        bug: BugArgs<7>,
    }

    #[derive(Parser, Debug)]
    struct Nine {
        #[command(flatten)]
        bug: BugArgs<9>,
    }

    fn first_line(e: &clap::Error) -> String {
        e.render().to_string().lines().next().unwrap().to_owned()
    }

    #[test]
    fn a_chapter_shows_its_own_mistakes_and_their_fixes() {
        let parse = |args: &[&str]| Seven::try_parse_from(args).unwrap().bug.exhibit;
        assert_eq!(parse(&["ch07"]), None);
        assert_eq!(parse(&["ch07", "--bug", "acne"]), Some(Bug::Acne.shown()));
        let fix = parse(&["ch07", "--fix", "cos3-diffuse"]);
        assert_eq!(fix, Some(Bug::Cos3Diffuse.fixed()));
        let nine = Nine::try_parse_from(["ch09", "--bug", "never-reflects"]).unwrap();
        assert_eq!(nine.bug.exhibit, Some(Bug::NeverReflects.shown()));
        assert_eq!(
            BugArgs::<11>::taught().collect::<Vec<_>>(),
            [Bug::DefocusFromCentre]
        );
    }

    #[test]
    fn another_chapters_mistake_is_refused_in_one_line() {
        let e = Seven::try_parse_from(["ch07", "--bug", "fuzz-absorbed"]).unwrap_err();
        assert_eq!(e.kind(), clap::error::ErrorKind::ValueValidation);
        assert_eq!(
            first_line(&e),
            "error: invalid value 'fuzz-absorbed' for '--bug <NAME>': chapter 7 shows acne, \
             no-gamma, cos3-diffuse; fuzz-absorbed is chapter 8's"
        );
        let e = Nine::try_parse_from(["ch09", "--fix", "gama"]).unwrap_err();
        assert_eq!(
            first_line(&e),
            "error: invalid value 'gama' for '--fix <NAME>': no such mistake; chapter 9 shows \
             glass-attenuation, never-reflects, leaving-schlick"
        );
    }

    #[test]
    fn bug_and_fix_together_are_refused() {
        let e = Seven::try_parse_from(["ch07", "--bug", "acne", "--fix", "acne"]).unwrap_err();
        assert_eq!(e.kind(), clap::error::ErrorKind::ArgumentConflict);
        let line = first_line(&e);
        assert_eq!(
            line,
            "error: the argument '--bug <NAME>' cannot be used with '--fix <NAME>'"
        );
    }

    #[test]
    fn only_no_gamma_changes_the_gamma() {
        for bug in Bug::ALL {
            let shown = BugArgs::<0> {
                exhibit: Some(bug.shown()),
            };
            let fixed = BugArgs::<0> {
                exhibit: Some(bug.fixed()),
            };
            assert_eq!(shown.gamma() == Gamma::Linear, bug == Bug::NoGamma);
            assert_eq!(fixed.gamma(), Gamma::Two);
        }
        assert_eq!(BugArgs::<7>::default().gamma(), Gamma::Two);
    }
}
