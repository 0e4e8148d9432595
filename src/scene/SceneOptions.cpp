#include <thirdeye/config/Binder.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/scene/SceneOptions.hpp>

namespace te {

void describe(Binder& b, SceneOptions& o) {
    auto s = b.group("scene", "The virtual object of the effects demos and where it stands");
    s.field("file", &o.file, "OBJ or glTF file (empty: the procedural scene.shape)");
    s.field("shape", &o.shape, "Procedural shape when scene.file is empty")
        .oneOf({"cube", "sphere", "torus"});
    s.field("up", &o.up, "The file's up axis, stood along the marker's z (shapes: z)")
        .oneOf({"y", "z"});
    s.field("size", &o.size, "Largest extent of the object").range(0.001, 100).unit("m");
    s.field("tilt", &o.tilt, "Rotation about the marker's x axis (a torus on its rim: 90)")
        .range(-180, 180)
        .unit("deg");
    s.field("lift", &o.lift, "Height of the object's base above the marker")
        .range(-10, 10)
        .unit("m");
    s.field("offset", &o.offset, "Where on the marker the object stands: x, y from its centre")
        .unit("m");
    s.field("color", &o.color,
            "Colour of shapes and of file parts without a material: r, g, b in 0..1")
        .range(0, 1);
    s.field("spin", &o.spin, "Rotation about the marker's normal").range(-3600, 3600).unit("deg/s");
    s.field("companion", &o.companion,
            "A small ball floating beside the object (objects shadowing each other)");
    s.field("everymarker", &o.everyMarker,
            "An object on every marker found (all in the anchor's world), not just the anchor");
    s.field("anchor", &o.anchor,
            "Marker whose coordinates are the effects' world (-1: the first found; a tracked "
            "board, tracker.board, takes precedence)")
        .atLeast(-1);
    s.field("pose.mode", &o.poseMode,
            "tracked: from the tracker; fixed: scene.pose.rvec/tvec; corners: solved from "
            "scene.pose.corners, the image of a scene.pose.size rectangle centred on the origin")
        .oneOf({"tracked", "fixed", "corners"});
    s.field("pose.rvec", &o.rvec, "fixed: rotation (Rodrigues) world -> OpenCV camera");
    s.field("pose.tvec", &o.tvec, "fixed: translation world -> OpenCV camera").unit("m");
    s.field("pose.corners", &o.corners,
            "corners: image positions x, y of the rectangle's top-left, top-right, "
            "bottom-right, bottom-left corners (8 values)")
        .unit("px");
    s.field("pose.size", &o.poseSize, "corners: width (x) and height (y) of that rectangle")
        .unit("m");
    auto ui = b.group("ui", "The live tuning panel (windowed mode)");
    ui.field("panel", &o.panel, "Show the tuning panel in a window (Tab hides it)");
    ui.field("savefile", &o.saveFile, "Where the panel's Save button writes");
}

void declareSceneParameters(Schema& s, const std::string& shape, double size) {
    SceneOptions o;
    o.shape = shape;
    o.size = static_cast<float>(size);
    declareEffectsParameters(s); // shadow.*, refraction.*, light.*: not in the framework schema
    Binder b = Binder::declaring(s);
    describe(b, o);
}

} // namespace te
