# The logic of MotionSketch: no QtWidgets here, so that everything is testable headless and
# usable from the CLI.
add_library(motionsketch_core STATIC
    Result.h LatestOnly.h
    motion/Skeleton.h motion/Skeleton.cpp
    motion/Motion.h motion/Motion.cpp
    motion/ForwardKinematics.h motion/ForwardKinematics.cpp
    motion/Resample.h motion/Resample.cpp
    motion/Units.h motion/Units.cpp
    motion/EulerAngles.h motion/EulerAngles.cpp
    humanoid/StickFigure.h humanoid/StickFigure.cpp
    humanoid/HumanoidMap.h humanoid/HumanoidMap.cpp
    humanoid/HumanoidDetection.h humanoid/HumanoidNames.cpp humanoid/HumanoidTopology.cpp
    humanoid/HumanoidMapFile.h humanoid/HumanoidMapFile.cpp
    io/BvhReader.h io/BvhReader.cpp
    io/BvhWriter.h io/BvhWriter.cpp
    io/AsfAmcReader.h io/AsfAmcReader.cpp
    io/AssimpImporter.h io/AssimpImporter.cpp io/AssimpPrecheck.h io/AssimpPrecheck.cpp
    io/NestingDepth.h io/NestingDepth.cpp
    io/LibraryPath.h io/LibraryPath.cpp
    io/GltfExporter.h io/GltfExporter.cpp
    io/FbxWriter.h io/FbxWriter.cpp
    io/ExportOptions.h io/ExportOptions.cpp
    io/WholeFile.h io/WholeFile.cpp
    io/MotionFile.h io/MotionFile.cpp
    playback/Playback.h playback/Playback.cpp
    analysis/BodyFrame.h analysis/BodyFrame.cpp
    analysis/PoseFeatures.h analysis/PoseFeatures.cpp
    analysis/KeyframeExtractor.h analysis/KeyframeExtractor.cpp
    analysis/MotionAnalysis.h analysis/MotionAnalysis.cpp
    analysis/JointPaths.h analysis/JointPaths.cpp
    database/Catalog.h database/Catalog.cpp
    database/LabelRule.h database/LabelRule.cpp
    database/LabelSuggestion.h database/LabelSuggestion.cpp
    database/MotionIndexer.h database/MotionIndexer.cpp
    database/MotionDatabase.h database/MotionDatabase.cpp
    database/ShippedCatalog.h database/ShippedCatalog.cpp
    database/SyntheticDatabase.h database/SyntheticDatabase.cpp
    search/Query.h search/Query.cpp
    search/FeatureDistance.h search/FeatureDistance.cpp
    search/Matcher.h search/Matcher.cpp
    search/SearchEngine.h search/SearchEngine.cpp
    search/LiveSearch.h search/LiveSearch.cpp
    sketch/Sketch.h sketch/Sketch.cpp
    sketch/SketchFile.h sketch/SketchFile.cpp
    sketch/SketchFormat.h
    sketch/SketchCensus.h sketch/SketchCensus.cpp
    sketch/SketchParser.h sketch/SketchParser.cpp
    sketch/NonFigureSynthesizer.h sketch/NonFigureSynthesizer.cpp
    sketch/SketchSynthesizer.h sketch/SketchSynthesizer.cpp
    sketch/Ink.h sketch/Ink.cpp
    sketch/StrokeGraph.h sketch/StrokeGraph.cpp
    sketch/SketchRecognizer.h sketch/SketchRecognizer.cpp
    sketch/RecognitionWeights.h
    sketch/HeadFinder.h sketch/HeadFinder.cpp
    sketch/FigureFit.h sketch/FigureFit.cpp
    sketch/FigureReading.h sketch/FigureReading.cpp
    sketch/JointPlacement.h sketch/JointPlacement.cpp
    sketch/PoseLifter.h sketch/PoseLifter.cpp
    sketch/DrawingView.h sketch/DrawingView.cpp
    sketch/ViewAgreement.h sketch/ViewAgreement.cpp
    sketch/TrailAgreement.h sketch/TrailAgreement.cpp
    sketch/SketchQuery.h sketch/SketchQuery.cpp
    demo/Puppet.h demo/Puppet.cpp
    demo/DemoPerformances.h demo/DemoPerformances.cpp
    demo/DemoLibrary.h demo/DemoLibrary.cpp
    compose/MotionCut.h compose/MotionCut.cpp
    compose/MotionAlign.h compose/MotionAlign.cpp
    compose/MotionBlend.h compose/MotionBlend.cpp
    compose/MotionSequence.h compose/MotionSequence.cpp
    compose/MotionMirror.h compose/MotionMirror.cpp
    compose/MotionSpeed.h compose/MotionSpeed.cpp
    compose/TimeWarp.h compose/TimeWarp.cpp
    compose/DrawnPose.h compose/DrawnPose.cpp
    compose/DrawingFit.h compose/DrawingFit.cpp
    compose/PoseWarp.h compose/PoseWarp.cpp
    compose/Retarget.h compose/Retarget.cpp
    compose/RootMotion.h compose/RootMotion.cpp
    compose/RouteBend.h compose/RouteBend.cpp
    compose/WalkCycle.h compose/WalkCycle.cpp
    compose/ReferencePose.h compose/ReferencePose.cpp
    compose/Character.h compose/Character.cpp
    compose/TransitionQuality.h compose/TransitionQuality.cpp
    compose/FootContact.h compose/FootContact.cpp
    compose/LegIk.h compose/LegIk.cpp
    compose/FootHold.h compose/FootHold.cpp
    compose/FootLock.h compose/FootLock.cpp
    models/ModelRoles.h
    models/FrameNumbering.h models/FrameNumbering.cpp
    models/FrameReference.h models/FrameReference.cpp
    models/MotionBelt.h models/MotionBelt.cpp
    models/MotionBeltCache.h models/MotionBeltCache.cpp
    models/PoseKeyframe.h models/PoseKeyframe.cpp
    models/ClipTableModel.h models/ClipTableModel.cpp
    models/MotionLibraryModel.h models/MotionLibraryModel.cpp
    models/SearchResultsModel.h models/SearchResultsModel.cpp
    models/SegmentsModel.h models/SegmentsModel.cpp
    models/ClipFilterModel.h models/ClipFilterModel.cpp
    compose/TransitionCost.h compose/TransitionCost.cpp
    graph/GraphNode.h graph/GraphNode.cpp
    graph/ClipLoader.h graph/ClipLoader.cpp
    graph/NodeEvaluator.h graph/NodeEvaluator.cpp
    graph/MotionGraph.h graph/MotionGraph.cpp
    graph/GraphEvaluator.h graph/GraphEvaluator.cpp
    graph/GraphJson.h graph/GraphJson.cpp
    graph/AutoComposer.h graph/AutoComposer.cpp
    graph/OutputSegments.h graph/OutputSegments.cpp
    i18n/PhraseBreaks.h i18n/PhraseBreaks.cpp i18n/Translations.h i18n/Translations.cpp
    project/Project.h project/Project.cpp
    project/Storyboard.h project/Storyboard.cpp
    project/ProjectDocument.h project/ProjectDocument.cpp
    project/ProjectFile.h project/ProjectFile.cpp
    project/ProjectRecovery.h project/ProjectRecovery.cpp
    project/ProjectMotion.h project/ProjectMotion.cpp
)
target_include_directories(motionsketch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motionsketch_core
    PUBLIC Qt6::Core Qt6::Concurrent Qt6::Sql Eigen3::Eigen
    PRIVATE assimp::assimp PkgConfig::XXHASH motionsketch_warnings)
set_target_properties(motionsketch_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The matcher's inner loops are the search: -O3 lets GCC vectorise them (bench_search).
set_source_files_properties(search/Matcher.cpp search/FeatureDistance.cpp
    PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
# On x86-64 the distance kernel also has an AVX2 version, picked at run time when the CPU has
# it; the rest of the program stays at the baseline instruction set.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_sources(motionsketch_core PRIVATE search/FeatureDistanceAvx2.cpp)
    target_compile_definitions(motionsketch_core PRIVATE MOTIONSKETCH_HAVE_AVX2_KERNEL)
    set_source_files_properties(search/FeatureDistanceAvx2.cpp
        PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
endif()
