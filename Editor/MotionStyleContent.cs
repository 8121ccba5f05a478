using MotionStyle.Authoring.Options;
using UnityEngine;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Editor
{
    /// <summary>Every label, tooltip and message of the package's editor UI, in one place.</summary>
    static class MotionStyleContent
    {
        public const string MenuPath = "Window/Animation/Motion Style Extractor";
        public const string WindowTitle = "Motion Style";
        public const string ProgressTitle = "Motion Style";
        public const string UndoExtract = "Extract Style Feature Sets";
        public const string UndoBake = "Bake Styled Clip";
        public const string UndoAddClips = "Add Clips";

        // Sections
        public static readonly GUIContent StyleClipsHeader = new GUIContent("Stylistic clips", "The clips whose style is extracted: one SF set asset each.");
        public static readonly GUIContent NeutralHeader = new GUIContent("Neutral library", "Neutral clips of the same actions; the best match of each stylistic clip is chosen by similarity after alignment.");
        public static readonly GUIContent OptionsHeader = new GUIContent("Options");
        public static readonly GUIContent WeightsHeader = new GUIContent("DOF weights by body part", "Weight u of every DOF of the part in similarity and alignment (Eq. 3). 0 leaves the part out.");
        public static readonly GUIContent AnalysisHeader = new GUIContent("Analysis");
        public static readonly GUIContent BakeHeader = new GUIContent("Bake styled clip", "Write a new AnimationClip with a style applied to a neutral, for users who do not want a runtime component.");
        public static readonly GUIContent BatchHeader = new GUIContent("Batch conversion", "A folder of stylistic clips and the neutral library to a folder of SF set assets, with a summary.");

        // Clip lists
        public static readonly GUIContent DropArea = new GUIContent("Drop clips or model files here", "Drag AnimationClips, or model files holding them, from the Project window.");
        public static readonly GUIContent AddSelection = new GUIContent("Add selected", "Add the AnimationClips selected in the Project window (clips inside selected model files too).");
        public static readonly GUIContent Clear = new GUIContent("Clear", "Remove every clip from the list.");
        public static readonly GUIContent StyleClips = new GUIContent("Clips", "Stylistic clips.");
        public static readonly GUIContent NeutralClips = new GUIContent("Clips", "Neutral clips, in addition to the folder's.");
        public static readonly GUIContent NeutralFolder = new GUIContent("Folder", "Every AnimationClip in this folder (and its subfolders) joins the library.");
        public static readonly GUIContent AnalyzedClip = new GUIContent("Analyze clip", "Which stylistic clip Analyze looks at.");

        // Options
        public static readonly GUIContent Rig = new GUIContent("Rig", "Auto: humanoid muscles for humanoid clips, bone rotations otherwise.");
        public static readonly GUIContent GenericReference = new GUIContent("Generic reference", "What generic bone rotations are measured from: the first neutral's rotation (shared, default) or each clip's first frame.");
        public static readonly GUIContent IncludeRootHeight = new GUIContent("Root height", "Keep the root's height (RootT.y, or the motion root's local height) as a DOF.");
        public static readonly GUIContent AnalysisRate = new GUIContent("Analysis rate (Hz)", "Clips are sampled at this rate for analysis, 10..1000 Hz (60 by convention).");
        public static readonly GUIContent OmegaMode = new GUIContent("Omega mode", "Per DOF: argmax J for each DOF (the paper's choice). Sequence: one omega for all DOFs, argmax J_seq.");
        public static readonly GUIContent OmegaMin = new GUIContent("Omega min (Hz)", "Lowest cue rate of the grid, Hz (0.5 by convention).");
        public static readonly GUIContent OmegaMax = new GUIContent("Omega max (Hz)", "Highest cue rate of the grid, Hz (15 by convention).");
        public static readonly GUIContent OmegaStep = new GUIContent("Omega step (Hz)", "Grid step, Hz (0.25 by convention).");
        public static readonly GUIContent Alignment = new GUIContent("Alignment", "Auto: by gait phase when both clips are gaits, CoTW otherwise.");
        public static readonly GUIContent CotwAuto = new GUIContent("CoTW auto", "Search CoTW's segment length and slack over the conventions' grid; off to give them.");
        public static readonly GUIContent CotwSegment = new GUIContent("CoTW segment (frames)", "Reference segment length at the analysis rate, frames; at least slack + 4.");
        public static readonly GUIContent CotwSlack = new GUIContent("CoTW slack (frames)", "How far segment boundaries may move, frames at the analysis rate.");
        public static readonly GUIContent OutputFolder = new GUIContent("Output folder", "Folder under Assets/ the SF set assets are written to; created when missing.");
        public static readonly GUIContent GaitPreset = new GUIContent("Gait preset", "The paper's gait weights: thighs and shoulders 2, hands and feet 1, toes and fingers 0, others 1.");
        public static readonly GUIContent UniformPreset = new GUIContent("Uniform", "Weight 1 for every body part.");

        // Actions
        public static readonly GUIContent Analyze = new GUIContent("Analyze", "Extract the selected stylistic clip without saving: chosen neutral, scores, J(omega), temporal ratio, previews.");
        public static readonly GUIContent Extract = new GUIContent("Extract", "Write one SF set asset per stylistic clip, named after it (never overwriting: ' 1', ' 2' are added). Updates to existing assets are undoable; new ones are removed by deleting them.");
        public static readonly GUIContent Convert = new GUIContent("Convert folder", "Convert every clip of the style folder against the neutral library, in one asset-editing batch.");
        public static readonly GUIContent Bake = new GUIContent("Bake styled clip", "Write a new AnimationClip: the neutral with the style applied.");

        // Analysis results
        public static readonly GUIContent ChosenNeutral = new GUIContent("Chosen neutral", "The candidate with the highest similarity G after alignment.");
        public static readonly GUIContent Candidates = new GUIContent("Candidates", "Similarity G of every neutral after CoTW, best first.");
        public static readonly GUIContent Temporal = new GUIContent("Temporal ratio", "Style duration over neutral duration: by gait cycles for gaits, by clip length otherwise. Above 1 is slower.");
        public static readonly GUIContent Elapsed = new GUIContent("Time", "Wall time of the extraction.");
        public static readonly GUIContent PreviewDof = new GUIContent("DOF", "Which DOF the curves below show.");
        public static readonly GUIContent JCurve = new GUIContent("J(omega)", "Correlation of the cue-spline approximation with the aligned neutral, over the omega grid (Hz), for this DOF.");
        public static readonly GUIContent JSeqCurve = new GUIContent("J_seq(omega)", "Weighted J over all DOFs.");
        public static readonly GUIContent StyleCurve = new GUIContent("Style Y", "The stylistic clip's DOF over time (s).");
        public static readonly GUIContent ApproxCurve = new GUIContent("Y approx", "Cue-spline approximation at the DOF's omega.");
        public static readonly GUIContent NeutralCurve = new GUIContent("Neutral N~", "The chosen neutral aligned onto the style.");
        public static readonly GUIContent MovementCurve = new GUIContent("Movement", "Movement feature Y - Y_approx (Eq. 10).");
        public static readonly GUIContent PostureCurve = new GUIContent("Posture", "Smoothed posture feature (Eq. 13).");

        // Bake
        public static readonly GUIContent BakeSet = new GUIContent("Style", "The SF set to apply. Empty: the last analysis.");
        public static readonly GUIContent BakeTarget = new GUIContent("Neutral clip", "The clip to style: same rig as the set.");
        public static readonly GUIContent BakeWeight = new GUIContent("Style weight", "w of Eq. 1: 0 the neutral, 1 the style as extracted, above 1 exaggerated (0..3).");
        public static readonly GUIContent FootCorrection = new GUIContent("Foot correction", "Humanoid: keep the neutral's foot IK goals, retimed, so Foot IK on the Animator state pins the feet. Generic rigs: not available.");
        public static readonly GUIContent BakeFolder = new GUIContent("Bake folder", "Folder under Assets/ the baked clip is written to.");

        // Batch
        public static readonly GUIContent BatchStyleFolder = new GUIContent("Style folder", "Folder of stylistic clips.");
        public static readonly GUIContent Recursive = new GUIContent("Include subfolders", "Also take clips from subfolders.");
        public static readonly GUIContent CopySummary = new GUIContent("Copy summary (Markdown)", "Copy the last run's summary table to the clipboard.");
        public static readonly GUIContent Overwrite = new GUIContent("Overwrite", "Update assets of the same name in place (keeping references) instead of adding ' 1', ' 2'.");

        // Inspector
        public static readonly GUIContent InspectorSummary = new GUIContent("Summary");
        public static readonly GUIContent InspectorPreview = new GUIContent("Preview", "Posture and movement of one DOF over the stylistic clip's time (s).");
        public static readonly GUIContent StoredValues = new GUIContent("Stored values");
        public static readonly GUIContent ExportJson = new GUIContent("Export .sfset…", "Write the features as a .sfset file (the CLI's JSON format).");

        // Messages
        public const string NoStyleClips = "Add at least one stylistic clip.";
        public const string NoNeutrals = "Add neutral clips or a neutral folder.";
        public const string NotAFolder = "Pick a folder.";
        public const string OutputNotUnderAssets = "The output folder must be under Assets/.";
        public const string NothingAnalyzed = "Press Analyze to see what the method finds for the selected clip.";
        public const string Cancelled = "Cancelled.";
        public const string CurvesUnavailable = "J(omega) curves are not stored in this set.";

        public static readonly Color StyleColor = new Color(0.95f, 0.55f, 0.2f);
        public static readonly Color ApproxColor = new Color(0.3f, 0.75f, 1f);
        public static readonly Color NeutralColor = new Color(0.6f, 0.6f, 0.6f);
        public static readonly Color FeatureColor = new Color(0.45f, 0.9f, 0.45f);
        public static readonly Color JColor = new Color(0.9f, 0.85f, 0.3f);

        static GUIContent[] s_PartLabels;

        /// <summary>One label per body part, in <see cref="BodyPart"/> order.</summary>
        public static GUIContent[] PartLabels
        {
            get
            {
                if (s_PartLabels != null) return s_PartLabels;
                var labels = new GUIContent[BodyPartWeights.PartCount];
                BodyPartWeights gait = BodyPartWeights.Gait();
                for (int i = 0; i < labels.Length; i++)
                    labels[i] = new GUIContent(PartName((BodyPart)i),
                        "Weight of this body part's DOFs, 0.." + BodyPartWeights.MaxWeight + " (gait preset: " + gait[(BodyPart)i] + ").");
                return s_PartLabels = labels;
            }
        }

        static string PartName(BodyPart part)
        {
            switch (part)
            {
                case BodyPart.Root: return "Root height";
                case BodyPart.UpperArm: return "Upper arms (shoulder joint)";
                case BodyPart.UpperLeg: return "Thighs";
                case BodyPart.LowerLeg: return "Lower legs";
                case BodyPart.Forearm: return "Forearms";
                case BodyPart.Shoulder: return "Shoulders (clavicles)";
                case BodyPart.Hand: return "Hands";
                case BodyPart.Foot: return "Feet";
                case BodyPart.Face: return "Face (eyes, jaw)";
                default: return part.ToString();
            }
        }
    }
}
