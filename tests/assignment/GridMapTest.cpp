#include <gtest/gtest.h>

#include <memory>

#include "ompl_pushr/assignment/GridDistanceCache.h"
#include "ompl_pushr/assignment/GridMap.h"

using namespace ompl_pushr;

TEST(GridMap, CoversTheWorkspaceLikeTheOriginal)
{
    // 4 x 6 m at scale 2: floor(4 * 2) + 1 = 9 columns, floor(6 * 2) + 1 = 13 rows (docs/original-pushr.md §4).
    const GridMap grid = GridMap::covering({0.0, 0.0, 4.0, 6.0}, 0.5);
    EXPECT_EQ(grid.width(), 9);
    EXPECT_EQ(grid.height(), 13);
    EXPECT_EQ(grid.freeCellCount(), 117u);
    const GridMap fine = GridMap::covering({0.0, 0.0, 4.0, 6.0}, 0.25);
    EXPECT_EQ(fine.width(), 17);
    EXPECT_EQ(fine.height(), 25);
}

TEST(GridMap, MapsPointsWithFloorOfOffsetOverCellSize)
{
    const GridMap grid = GridMap::covering({0.0, 0.0, 4.0, 6.0}, 0.5);
    EXPECT_EQ(grid.cellOf(3.5, 3.0), (GridCell{7, 6}));   // ex9 task1 pickup
    EXPECT_EQ(grid.cellOf(2.5, 3.5), (GridCell{5, 7}));   // ex9 task2 pickup
    EXPECT_EQ(grid.cellOf(4.0, 6.0), (GridCell{8, 12}));  // the upper corner still has a cell
    EXPECT_EQ(grid.cellOf(0.49, 0.51), (GridCell{0, 1}));
    EXPECT_EQ(grid.cellOf(-0.1, 0.0), (GridCell{-1, 0}));
    // ex4 at scale 4: (0.75, 2) -> (3, 8) and (1.6, 2.5) -> (6, 10).
    const GridMap fine = GridMap::covering({0.0, 0.0, 4.0, 6.0}, 0.25);
    EXPECT_EQ(fine.cellOf(0.75, 2.0), (GridCell{3, 8}));
    EXPECT_EQ(fine.cellOf(1.6, 2.5), (GridCell{6, 10}));
    // A cell size that is not a power of two: 0.3 * (1 / 0.1) must land in cell 3, not 2.
    const GridMap tenth(40, 40, 0.1, 0.0, 0.0);
    EXPECT_EQ(tenth.cellOf(0.3, 0.7), (GridCell{3, 7}));
    // An offset origin.
    const GridMap shifted = GridMap::covering({-1.0, 2.0, 1.0, 3.0}, 0.5);
    EXPECT_EQ(shifted.cellOf(-1.0, 2.0), (GridCell{0, 0}));
    EXPECT_EQ(shifted.cellOf(0.9, 2.6), (GridCell{3, 1}));
}

TEST(GridMap, BlocksCellsThatObstaclesOverlapButNotThoseTheyOnlyTouch)
{
    GridMap grid(4, 4, 1.0, 0.0, 0.0);
    // A box exactly covering cell (1, 1): its edges coincide with the neighbours' edges.
    grid.blockObstacles({OrientedBox{1.5, 1.5, 0.0, 0.5, 0.5}}, {});
    EXPECT_FALSE(grid.isFree({1, 1}));
    EXPECT_TRUE(grid.isFree({0, 1}));
    EXPECT_TRUE(grid.isFree({2, 1}));
    EXPECT_TRUE(grid.isFree({1, 2}));
    EXPECT_EQ(grid.freeCellCount(), 15u);
    // A small disc in the corner of four cells blocks all four.
    grid.blockObstacles({}, {Circle{3.0, 3.0, 0.1}});
    EXPECT_FALSE(grid.isFree({2, 2}));
    EXPECT_FALSE(grid.isFree({3, 3}));
    EXPECT_FALSE(grid.isFree({2, 3}));
    EXPECT_EQ(grid.freeCellCount(), 11u);
    EXPECT_FALSE(grid.isFree({4, 0}));  // outside
}

TEST(GridDistanceCache, GivesShortestPathsAroundObstacles)
{
    auto grid = std::make_shared<GridMap>(5, 3);
    // A wall at x = 2 with a gap at the top row.
    grid->setBlocked({2, 0});
    grid->setBlocked({2, 1});
    const GridDistanceCache distances(grid);
    const int from = grid->indexOf({0, 0});
    const int to = grid->indexOf({4, 0});
    EXPECT_EQ(distances.distance(from, to), 8);  // up 2, across 4, down 2
    EXPECT_EQ(distances.distance(from, from), 0);
    EXPECT_EQ(distances.distance(from, grid->indexOf({2, 0})), GridDistanceCache::kUnreachable);
    grid->setBlocked({2, 2});
    const GridDistanceCache walled(grid);
    EXPECT_EQ(walled.distance(from, to), GridDistanceCache::kUnreachable);
    EXPECT_EQ(walled.cachedTargets(), 1u);
}
