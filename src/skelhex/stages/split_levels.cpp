// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/split_levels.h"

#include <algorithm>
#include <climits>
#include <queue>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "skelhex/core/error.h"

namespace skelhex {
namespace {

// Union-find whose invariant is level[i] = level[parent[i]] + offset[i].
class PotentialForest {
public:
    explicit PotentialForest(int n) : parent_(n), offset_(n, 0), size_(n, 1)
    {
        for (int i = 0; i < n; ++i) parent_[i] = i;
    }

    // The root of i and level[i] - level[root].
    std::pair<int, long long> find(int i)
    {
        int root = i;
        long long total = 0;
        while (parent_[root] != root) {
            total += offset_[root];
            root = parent_[root];
        }
        // Path compression: every node on the way points to the root with its full offset.
        long long remaining = total;
        while (parent_[i] != i) {
            const int next = parent_[i];
            const long long step = offset_[i];
            parent_[i] = root;
            offset_[i] = remaining;
            remaining -= step;
            i = next;
        }
        return {root, total};
    }

    // Records level[to] = level[from] + w; false when it contradicts what is known.
    bool unite(int from, int to, long long w)
    {
        auto [root_from, pot_from] = find(from);
        auto [root_to, pot_to] = find(to);
        if (root_from == root_to) return pot_to - pot_from == w;
        // level[root_to] = level[root_from] + pot_from + w - pot_to
        long long root_offset = pot_from + w - pot_to;
        if (size_[root_to] > size_[root_from]) {
            std::swap(root_from, root_to);
            root_offset = -root_offset;
        }
        parent_[root_to] = root_from;
        offset_[root_to] = root_offset;
        size_[root_from] += size_[root_to];
        return true;
    }

private:
    std::vector<int> parent_;
    std::vector<long long> offset_;
    std::vector<int> size_;
};

// The cycle closed by constraint `closing`: a path from its `to` back to its `from` through the
// constraints before it (breadth first), then the constraint itself.
std::string describe_cycle(const std::vector<LevelConstraint>& constraints, size_t closing, int n)
{
    std::vector<std::vector<std::pair<int, long long>>> adjacent(n);  // (neighbour, level change)
    for (size_t c = 0; c < closing; ++c) {
        const LevelConstraint& k = constraints[c];
        adjacent[k.from].push_back({k.to, k.offset});
        adjacent[k.to].push_back({k.from, -k.offset});
    }
    const LevelConstraint& last = constraints[closing];
    std::vector<int> previous(n, -2);
    std::vector<long long> change(n, 0);
    std::queue<int> queue;
    previous[last.to] = -1;
    queue.push(last.to);
    while (!queue.empty() && previous[last.from] == -2) {
        const int i = queue.front();
        queue.pop();
        for (const auto& [j, w] : adjacent[i]) {
            if (previous[j] != -2) continue;
            previous[j] = i;
            change[j] = change[i] + w;
            queue.push(j);
        }
    }
    std::vector<int> path;  // last.to, ..., last.from
    for (int i = last.from; i != -1; i = previous[i]) path.push_back(i);
    std::reverse(path.begin(), path.end());
    std::ostringstream out;
    out << "elements";
    for (int i : path) out << " " << i << " ->";
    out << " " << last.to << " change level by " << change[last.from] + last.offset << " around the loop";
    return out.str();
}

}  // namespace

std::vector<int> solve_split_levels(int n_variables,
                                    const std::vector<LevelConstraint>& constraints,
                                    const std::vector<int>& lower_bounds)
{
    if (n_variables < 0) throw InputError("split levels: negative number of elements");
    if (!lower_bounds.empty() && static_cast<int>(lower_bounds.size()) != n_variables) {
        throw InputError("split levels: " + std::to_string(lower_bounds.size()) + " lower bounds for " +
                         std::to_string(n_variables) + " elements");
    }
    PotentialForest forest(n_variables);
    for (size_t c = 0; c < constraints.size(); ++c) {
        const LevelConstraint& k = constraints[c];
        if (k.from < 0 || k.from >= n_variables || k.to < 0 || k.to >= n_variables) {
            throw InputError("split levels: constraint " + std::to_string(c) + " names an element out of range");
        }
        if (!forest.unite(k.from, k.to, k.offset)) {
            throw InputError("split levels: inconsistent cycle of constraints: " +
                             describe_cycle(constraints, c, n_variables) +
                             " instead of 0 (a cone on a loop of the skeleton?)");
        }
    }
    // Each component is level = c + potential; the least c meets every lower bound and 0.
    std::vector<long long> potential(n_variables);
    std::vector<int> root(n_variables);
    std::vector<long long> base(n_variables, LLONG_MIN);
    for (int i = 0; i < n_variables; ++i) {
        std::tie(root[i], potential[i]) = forest.find(i);
        const long long bound = lower_bounds.empty() ? 0 : std::max(0, lower_bounds[i]);
        base[root[i]] = std::max(base[root[i]], bound - potential[i]);
    }
    std::vector<int> levels(n_variables);
    for (int i = 0; i < n_variables; ++i) levels[i] = static_cast<int>(base[root[i]] + potential[i]);
    return levels;
}

}  // namespace skelhex
