//! The macros that make the registry's lists into the enums a file is read into: one
//! line per item (`MoveTo(prim::MoveToForm)`), from which each enum, its dispatch to the
//! item's form and its documentation follow. See [`crate::registry`] for the lists.

/// Makes the node enum: each `Name(Form)` line a variant whose content is the form,
/// built through [`deft_framework::form::NodeForm`].
macro_rules! node_vocabulary {
    (
        $(#[doc = $doc:literal])+
        $vocab:ident, $name:ident as $word:literal { $( $variant:ident($form:ty) ),* $(,)? }
    ) => {
        $(#[doc = $doc])+
        #[derive(Clone, Debug, PartialEq, serde::Deserialize)]
        #[serde(rename = $word)]
        // A scenario holds one plant choice, read once: the size of its largest form
        // (the finger rig with its sensor forms) costs nothing worth a box.
        #[allow(clippy::large_enum_variant)]
        pub enum $name {
            $( #[doc = concat!("See [`", stringify!($form), "`].")] $variant($form), )*
        }

        impl deft_framework::form::FormValue for $name {
            fn syntax() -> String {
                $word.into()
            }
        }

        impl $name {
            /// The node, built through its form.
            pub fn build(
                &self,
                b: &mut dyn deft_framework::form::Builder<$vocab>,
            ) -> Option<Box<dyn deft_framework::Node>> {
                match self {
                    $( $name::$variant(form) => deft_framework::form::NodeForm::<$vocab>::build(form, b), )*
                }
            }

            /// The name the file writes.
            pub fn name(&self) -> &'static str {
                match self {
                    $( $name::$variant(_) => stringify!($variant), )*
                }
            }

            /// Every node's documentation, in the list's order.
            pub fn docs() -> Vec<deft_framework::form::ItemDoc> {
                vec![ $( <$form as deft_framework::form::Documented>::DOC, )* ]
            }
        }
    };
}

/// Makes the event enum and the enum of event kinds that metrics name: each
/// `Name(Form)` or bare `Name = Form` (a unit form, written without parentheses) line
/// is a variant, built through [`deft_framework::form::EventForm`].
macro_rules! event_vocabulary {
    (
        $(#[doc = $doc:literal])+
        $vocab:ident, $name:ident as $word:literal, $kinds:ident as $kinds_word:literal {
            units { $( $unit:ident = $unit_form:ty ),* $(,)? }
            forms { $( $variant:ident($form:ty) ),* $(,)? }
        }
    ) => {
        $(#[doc = $doc])+
        #[derive(Clone, Debug, PartialEq, serde::Deserialize)]
        #[serde(rename = $word)]
        pub enum $name {
            $( #[doc = concat!("See [`", stringify!($unit_form), "`].")] $unit, )*
            $( #[doc = concat!("See [`", stringify!($form), "`].")] $variant($form), )*
        }

        impl deft_framework::form::FormValue for $name {
            fn syntax() -> String {
                $word.into()
            }
        }

        impl $name {
            /// The detector, built through its form.
            pub fn build(
                &self,
                b: &mut dyn deft_framework::form::Builder<$vocab>,
            ) -> Option<Box<dyn deft_framework::Detector>> {
                use deft_framework::form::EventForm;
                match self {
                    $( $name::$unit => EventForm::<$vocab>::build(&<$unit_form>::default(), b), )*
                    $( $name::$variant(form) => EventForm::<$vocab>::build(form, b), )*
                }
            }

            /// The event's name as files write it.
            pub fn name(&self) -> &'static str {
                use deft_framework::form::Documented;
                match self {
                    $( $name::$unit => <$unit_form>::DOC.name, )*
                    $( $name::$variant(_) => <$form>::DOC.name, )*
                }
            }

            /// Every event's documentation, in the list's order.
            pub fn docs() -> Vec<deft_framework::form::ItemDoc> {
                vec![
                    $( <$unit_form as deft_framework::form::Documented>::DOC, )*
                    $( <$form as deft_framework::form::Documented>::DOC, )*
                ]
            }
        }

        /// An event kind, as metrics name it (`TrueForceAtEvent(Contact)`): every event
        /// of the vocabulary.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
        #[serde(rename = $kinds_word)]
        pub enum $kinds {
            $( #[doc = concat!("The kind of [`", stringify!($unit_form), "`].")] $unit, )*
            $( #[doc = concat!("The kind of [`", stringify!($form), "`].")] $variant, )*
        }

        impl deft_framework::form::FormValue for $kinds {
            fn syntax() -> String {
                $kinds_word.into()
            }
        }

        impl $kinds {
            /// The kind its detector raises.
            pub fn kind(self) -> deft_framework::EventKind {
                match self {
                    $( $kinds::$unit => <$unit_form as deft_framework::form::EventForm<$vocab>>::KIND, )*
                    $( $kinds::$variant => <$form as deft_framework::form::EventForm<$vocab>>::KIND, )*
                }
            }

            /// Every kind's name, in the list's order.
            pub const NAMES: &[&str] = &[ $( stringify!($unit), )* $( stringify!($variant), )* ];
        }
    };
}

/// Makes the plant enum: each `Name(Form)` line a variant, built through
/// [`deft_framework::form::PlantForm`].
macro_rules! plant_vocabulary {
    (
        $(#[doc = $doc:literal])+
        $name:ident as $word:literal { $( $variant:ident($form:ty) ),* $(,)? }
    ) => {
        $(#[doc = $doc])+
        #[derive(Clone, Debug, PartialEq, serde::Deserialize)]
        #[serde(rename = $word)]
        // A scenario holds one plant choice, read once: the size of its largest form
        // (the finger rig with its sensor forms) costs nothing worth a box.
        #[allow(clippy::large_enum_variant)]
        pub enum $name {
            $( #[doc = concat!("See [`", stringify!($form), "`].")] $variant($form), )*
        }

        impl deft_framework::form::FormValue for $name {
            fn syntax() -> String {
                $word.into()
            }
        }

        impl $name {
            /// Every plant's name, in the list's order.
            pub const NAMES: &[&str] = &[ $( stringify!($variant), )* ];

            /// The plant, or what is wrong with its form (a path from the plant: a
            /// variant's named fields are written directly inside its parentheses).
            pub fn build(&self) -> Result<Box<dyn deft_framework::Plant>, deft_framework::form::FormError> {
                use deft_framework::form::PlantForm;
                match self {
                    $( $name::$variant(form) => form.build(), )*
                }
            }

            /// The plant of that name with its defaults (`None`: no such plant).
            pub fn default_plant(name: &str) -> Option<Result<Box<dyn deft_framework::Plant>, deft_framework::form::FormError>> {
                use deft_framework::form::PlantForm;
                match name {
                    $( stringify!($variant) => Some(<$form>::default_plant()), )*
                    _ => None,
                }
            }

            /// Every plant's documentation, in the list's order.
            pub fn docs() -> Vec<deft_framework::form::ItemDoc> {
                vec![ $( <$form as deft_framework::form::Documented>::DOC, )* ]
            }

            /// What the plants name below them (objects, fixtures), in the list's order.
            pub fn parts() -> Vec<deft_framework::form::ItemDoc> {
                [ $( <$form as deft_framework::form::PlantForm>::PARTS, )* ].concat()
            }
        }
    };
}
