// The 80 COCO object classes in the standard COCO-80 order (ids 0..79), the vocabulary of
// robots' detections, the simulated detector and every per-place object histogram.
#ifndef PLACEGRAPH_SERVICE_CORE_COCO_CLASSES_H_
#define PLACEGRAPH_SERVICE_CORE_COCO_CLASSES_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace placegraph::core {

inline constexpr int kNumCocoClasses = 80;  // = kObjectClassCount of the map model

inline constexpr std::array<std::string_view, kNumCocoClasses> kCocoClassNames = {
    "person",        "bicycle",      "car",           "motorcycle",    "airplane",     "bus",
    "train",         "truck",        "boat",          "traffic light", "fire hydrant", "stop sign",
    "parking meter", "bench",        "bird",          "cat",           "dog",          "horse",
    "sheep",         "cow",          "elephant",      "bear",          "zebra",        "giraffe",
    "backpack",      "umbrella",     "handbag",       "tie",           "suitcase",     "frisbee",
    "skis",          "snowboard",    "sports ball",   "kite",          "baseball bat", "baseball glove",
    "skateboard",    "surfboard",    "tennis racket", "bottle",        "wine glass",   "cup",
    "fork",          "knife",        "spoon",         "bowl",          "banana",       "apple",
    "sandwich",      "orange",       "broccoli",      "carrot",        "hot dog",      "pizza",
    "donut",         "cake",         "chair",         "couch",         "potted plant", "bed",
    "dining table",  "toilet",       "tv",            "laptop",        "mouse",        "remote",
    "keyboard",      "cell phone",   "microwave",     "oven",          "toaster",      "sink",
    "refrigerator",  "book",         "clock",         "vase",          "scissors",     "teddy bear",
    "hair drier",    "toothbrush"};

// The id of a class name ("dining table" -> 60), nullopt for an unknown name.
std::optional<uint16_t> CocoClassId(std::string_view name);

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_COCO_CLASSES_H_
