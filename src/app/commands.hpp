#pragma once
// Subcommands of the `regrip` CLI. Each add* function registers one command
// group; a command's callback throws InputError for bad input (main turns it
// into one message and exit status 2).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/grasp_sequence.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

/// The --puzzle option shared by commands: the puzzle directory, default bundled.
void addPuzzleOption(CLI::App& cmd, std::string& dir);
std::filesystem::path puzzleDirOrDefault(const std::string& dir);
/// The --robot FILE option of every command that loads the robot: a robot file
/// (docs/robot.md) instead of <puzzle>/robot.yaml, e.g. the puzzle's second
/// placement robot_far.yaml. Pass the string to loadRobotOption (empty: the
/// puzzle's own); solveStoreOrDefault names the default store after it.
/// It adds --package-path too (addPackagePathOption).
CLI::Option* addRobotOption(CLI::App& cmd, std::string& file);
/// --package-path DIR (repeatable): ROS package roots for package:// URIs, searched
/// first (docs/robot.md, "URDF support"); loadRobotOption passes them on.
void addPackagePathOption(CLI::App& cmd);
/// The directories given with --package-path to the command that runs.
std::vector<std::filesystem::path> packagePathOption();

void addSceneCommands(CLI::App& app);         // cmd_scene.cpp: scene check | export
void addBenchCommands(CLI::App& app);         // cmd_bench.cpp: bench ompl | object (+ addRobotBenchCommands)
void addRoadmapCommands(CLI::App& app);       // cmd_roadmap.cpp: roadmap build | info
void addPlanCommands(CLI::App& app);          // cmd_plan.cpp: plan object
void addPlanValidateCommand(CLI::App& plan);  // cmd_plan_validate.cpp: plan validate | identity
void addRobotCommands(CLI::App& app);         // cmd_robot.cpp: grasps check, zones build | info
void addRobotMeshCommands(CLI::App& app);     // cmd_robot_meshes.cpp: robot export-meshes
void addRobotBenchCommands(CLI::App& bench);  // cmd_robot.cpp: bench ik (and other robot kernels)
void addRobotSetupCommand(CLI::App& app);     // cmd_robot_setup.cpp: robot setup (an SRDF)
void addViewCommands(CLI::App& app);          // cmd_view.cpp: view
void addSolveCommands(CLI::App& app);         // cmd_solve.cpp: solve (paper III-D)
void addSolveBenchCommands(CLI::App& bench);  // cmd_bench_solve.cpp: bench solve (paper Table I)
void addTableBenchCommands(CLI::App& bench);  // cmd_bench_tables.cpp: bench table1 | table2 (paper Tables I, II)
void addGrowthBenchCommand(CLI::App& bench);  // cmd_bench_growth.cpp: bench growth (no operator, beside OMPL)

/// The median of `v` (the mean of the middle two for an even count; 0 when empty):
/// the benches' summary statistic (cmd_bench.cpp).
double median(std::vector<double> v);
/// @throws InputError naming --planner for a name OMPL's support does not know (cmd_bench.cpp).
void checkPlannerNames(const std::vector<std::string>& planners);

/// cmd_grasps_generate.cpp: grasps generate-ring; cmd_bench_grasps.cpp: bench grasps.
void addGraspsGenerateCommand(CLI::App& grasps);
void addGraspsBenchCommands(CLI::App& bench);

/// The --grasps option of the commands that use the puzzle's robot: a grasp set
/// (regrip-grasps/1) instead of <puzzle>/grasps.yaml.
void addGraspsOption(CLI::App& cmd, std::string& file);
/// The robot of --robot (empty: the puzzle's robot.yaml) with the --package-path
/// roots, with the grasp set of
/// --grasps when `grasps_file` is not empty.
grasps::PuzzleRobot loadRobotOption(const scene::Puzzle& puzzle, const std::string& robot_file,
                                    const std::string& grasps_file = {});

/// The --m option of solve and bench solve: a positive number of grasps, or 'all' (0).
/// @throws InputError for anything else.
int parseMOption(const std::string& m);
/// --evaluation: "sequential" or "lockstep". @throws InputError naming --evaluation.
manipulation::Evaluation parseEvaluationOption(const std::string& name);
/// --store, or (when empty) the store of the puzzle and robot file in the user cache
/// (manipulation::defaultStorePath(puzzle, robot.file)), grown and given
/// zones once with progress on stderr (manipulation::prepareStore); Ctrl-C there
/// ends the process with status 130, the store keeping what was committed.
std::filesystem::path solveStoreOrDefault(const std::string& store, const scene::Puzzle& puzzle,
                                          const grasps::PuzzleRobot& robot, std::uint64_t seed);

}  // namespace regrip::app
