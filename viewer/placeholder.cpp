// Placeholder so the library exists before the renderer lands.
namespace mocap::viewer {
int placeholder() { return 0; }
}
