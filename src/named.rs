//! Fieldless enums with one text name per variant, written once: [`named_enum!`] gives the enum explicit
//! discriminants, `name()`, `ALL`, `Display`, `FromStr`, serde (a string both ways) and, with the `cli`
//! feature, `clap::ValueEnum`, all from the same table.

/// Declares `enum NAME as "what" { Variant = discriminant => "text" [or legacy "old-text" ...], ... }`
/// ("what" names the kind of word in `FromStr` errors: "unknown what `x` (a | b)").
///
/// The discriminants are explicit, so numbers derived from them (seed path components) do not depend on the
/// declaration order; the derived `Ord` follows the discriminants. Reading also accepts the `legacy`
/// spellings (files written by earlier versions); writing and the command line use the name only.
macro_rules! named_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident as $what:literal {
            $(
                $(#[$vmeta:meta])*
                $variant:ident = $value:literal => $text:literal $(or legacy $legacy:literal)*
            ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        $vis enum $name {
            $( $(#[$vmeta])* $variant = $value ),+
        }

        impl $name {
            /// Every variant, in declaration order.
            pub const ALL: [$name; [$($text),+].len()] = [$($name::$variant),+];
            /// The names of [`Self::ALL`], in the same order.
            pub const NAMES: [&'static str; [$($text),+].len()] = [$($text),+];

            /// The text name (serde, the command line, file names, CSV).
            pub const fn name(self) -> &'static str {
                match self {
                    $( $name::$variant => $text ),+
                }
            }

            /// The variant of a name (or of a legacy spelling).
            pub fn from_name(s: &str) -> Option<$name> {
                match s {
                    $( $text $(| $legacy)* => Some($name::$variant), )+
                    _ => None,
                }
            }

            /// The explicit discriminant.
            pub const fn discriminant(self) -> u64 {
                self as u64
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        /// The name only (the command line and bindings); legacy spellings are for reading files.
        impl std::str::FromStr for $name {
            type Err = String;
            fn from_str(s: &str) -> std::result::Result<$name, String> {
                $name::ALL.iter().copied().find(|v| v.name() == s).ok_or_else(|| {
                    format!("unknown {} `{s}` ({})", $what, $name::NAMES.join(" | "))
                })
            }
        }

        impl serde::Serialize for $name {
            fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }

        impl<'de> serde::Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
                struct Visit;
                impl serde::de::Visitor<'_> for Visit {
                    type Value = $name;
                    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(f, "one of {}", $name::NAMES.join(", "))
                    }
                    fn visit_str<E: serde::de::Error>(self, v: &str) -> std::result::Result<$name, E> {
                        $name::from_name(v).ok_or_else(|| E::unknown_variant(v, &$name::NAMES))
                    }
                }
                d.deserialize_str(Visit)
            }
        }

        #[cfg(feature = "cli")]
        impl clap::ValueEnum for $name {
            fn value_variants<'a>() -> &'a [Self] {
                &$name::ALL
            }
            fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
                Some(clap::builder::PossibleValue::new(self.name()))
            }
        }
    };
}

pub(crate) use named_enum;

#[cfg(test)]
mod tests {
    named_enum! {
        /// A test enum.
        enum Colour as "colour" {
            Red = 3 => "red",
            DarkBlue = 1 => "dark-blue" or legacy "darkblue",
        }
    }

    #[test]
    fn names_discriminants_and_serde_agree() {
        assert_eq!(Colour::ALL, [Colour::Red, Colour::DarkBlue]);
        assert_eq!(Colour::NAMES, ["red", "dark-blue"]);
        assert_eq!((Colour::Red.discriminant(), Colour::DarkBlue.discriminant()), (3, 1));
        assert!(Colour::DarkBlue < Colour::Red, "Ord follows the discriminants");
        for c in Colour::ALL {
            let json = serde_json::to_string(&c).unwrap();
            assert_eq!(json, format!("\"{}\"", c.name()));
            assert_eq!(serde_json::from_str::<Colour>(&json).unwrap(), c);
            assert_eq!(Colour::from_name(&c.to_string()), Some(c));
        }
        assert_eq!(serde_json::from_str::<Colour>("\"darkblue\"").unwrap(), Colour::DarkBlue);
        let err = serde_json::from_str::<Colour>("\"green\"").unwrap_err().to_string();
        assert!(err.contains("green") && err.contains("dark-blue"), "{err}");
        assert!(serde_json::from_str::<Colour>("3").is_err());
        assert_eq!("dark-blue".parse::<Colour>(), Ok(Colour::DarkBlue));
        assert_eq!("darkblue".parse::<Colour>(), Err("unknown colour `darkblue` (red | dark-blue)".to_string()));
    }
}
