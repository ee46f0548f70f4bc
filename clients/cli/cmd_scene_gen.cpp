// mirsplan scene-gen: a deterministic synthetic abdomen and a plan request for it.
#include <cstdio>
#include <exception>

#include <mirsplan/synthetic_scene.h>

#include "clients/cli/commands.h"
#include "clients/cli/files.h"

namespace mirsplan::cli {

int run_scene_gen(Arguments& args) {
  SyntheticAbdomenOptions options;
  std::string scene_out, request_out;
  return run_command(
      "scene-gen",
      [&] {
        options.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 2147483647L));
        options.organs = static_cast<int>(args.integer("organs", options.organs, 2, 1000));
        options.points = static_cast<int>(
            args.integer("points", options.points, kMinOrganPoints, kMaxOrganPoints));
        options.clutter = static_cast<int>(args.integer("clutter", 0, 0, kMaxClutter));
        scene_out = args.value("scene-out").value_or("scene.json");
        request_out = args.value("request-out").value_or("request.json");
        args.finish();
      },
      [&]() -> int {
        const SyntheticAbdomen abdomen = make_synthetic_abdomen(options);
        // Serialise both before writing either, so a failure leaves no half pair.
        const std::string scene_text = api::scene_text(abdomen.scene) + "\n";
        const std::string request_text = api::plan_request_to_json(abdomen.request).dump(1) + "\n";
        write_file_atomically(scene_out, scene_text);
        write_file_atomically(request_out, request_text);
        std::size_t points = 0;
        for (const auto& o : abdomen.scene.objects)
          for (const auto& p : o.parts) points += p.points.size();
        std::fprintf(stderr, "wrote %s (%zu objects, %zu points) and %s\n", scene_out.c_str(),
                     abdomen.scene.objects.size(), points, request_out.c_str());
        return 0;
      });
}

}  // namespace mirsplan::cli
