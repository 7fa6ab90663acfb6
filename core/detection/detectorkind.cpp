#include "detection/detectorkind.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <tuple>

#include <opencv2/objdetect.hpp>

#include "detection/neighbours.h"
#include "detection/stumpcascade.h"

namespace tandem {

bool rectLess(const cv::Rect& a, const cv::Rect& b)
{
    return std::tie(a.y, a.x, a.width, a.height) < std::tie(b.y, b.x, b.width, b.height);
}

void unite(SearchRegion& into, const SearchRegion& other)
{
    into.region |= other.region;
    into.minSize = cv::Size(std::min(into.minSize.width, other.minSize.width),
        std::min(into.minSize.height, other.minSize.height));
    into.maxSize = cv::Size(std::max(into.maxSize.width, other.maxSize.width),
        std::max(into.maxSize.height, other.maxSize.height));
}

QStringList DetectorKind::names() const
{
    QStringList out;
    for (int i = 0; i < size(); ++i) {
        out << info(i).name;
    }
    return out;
}

CascadeKind::CascadeKind(CascadeBank bank)
    : m_bank(std::move(bank))
{ }

DetectorModelInfo CascadeKind::info(int index) const
{
    const CascadeInfo& c = m_bank.info(index);
    return {c.name, c.path, c.windowSize, c.role};
}

int CascadeKind::gateIndex() const
{
    int gate = -1;
    for (int i = 0; i < m_bank.size(); ++i) {
        if (m_bank.info(i).role == CascadeRole::All) {
            if (gate >= 0) {
                return -1; // two All cascades: no single gate
            }
            gate = i;
        }
    }
    return m_bank.size() > 1 ? gate : -1;
}

std::vector<CascadeKind::GateRegion> CascadeKind::gateRegions(
    const std::vector<cv::Rect>& rawHits, const cv::Rect& within, const SearchOptions& search)
{
    std::vector<GateRegion> regions;
    if (rawHits.empty()) {
        return regions;
    }
    // One region per cluster of the gate's raw hits: their bounding box grown by the gate
    // margin, their sizes widened by the gate's tolerance.
    const NeighbourGroup group = groupNeighbours(rawHits, search.groupEps);
    const int clusters = *std::max_element(group.labels.begin(), group.labels.end()) + 1;
    regions.resize(size_t(clusters));
    std::vector<bool> used(size_t(clusters), false);
    for (size_t k = 0; k < rawHits.size(); ++k) {
        const cv::Rect& r = rawHits[k];
        GateRegion& g = regions[size_t(group.labels[k])];
        if (!used[size_t(group.labels[k])]) {
            used[size_t(group.labels[k])] = true;
            g = {r, r.size(), r.size()};
            continue;
        }
        g.region |= r;
        g.minSize
            = cv::Size(std::min(g.minSize.width, r.width), std::min(g.minSize.height, r.height));
        g.maxSize
            = cv::Size(std::max(g.maxSize.width, r.width), std::max(g.maxSize.height, r.height));
    }
    const double tol = search.gateSizeTolerance;
    const double margin = search.gateMargin;
    for (GateRegion& g : regions) {
        const int mx = int(std::ceil(margin * g.maxSize.width));
        const int my = int(std::ceil(margin * g.maxSize.height));
        g.region = cv::Rect(
            g.region.x - mx, g.region.y - my, g.region.width + 2 * mx, g.region.height + 2 * my);
        g.minSize = cv::Size(int(std::floor(g.minSize.width * (1.0 - tol))),
            int(std::floor(g.minSize.height * (1.0 - tol))));
        g.maxSize = cv::Size(int(std::ceil(g.maxSize.width * (1.0 + tol))),
            int(std::ceil(g.maxSize.height * (1.0 + tol))));
    }
    mergeOverlapping(regions);
    for (GateRegion& g : regions) {
        g.region &= within;
    }
    std::erase_if(regions, [](const GateRegion& g) { return g.region.empty(); });
    return regions;
}

void mergeOverlapping(std::vector<SearchRegion>& regions)
{
    for (bool merged = true; merged;) {
        merged = false;
        for (size_t a = 0; a < regions.size() && !merged; ++a) {
            for (size_t b = a + 1; b < regions.size() && !merged; ++b) {
                // Windows of disjoint size ranges are never the same window: regions that
                // share no size are searched apart, not as their union at every size of both
                // (a near robot's region over the whole frame at its sizes would otherwise give
                // every other region all its sizes).
                const SearchRegion& ra = regions[a];
                const SearchRegion& rb = regions[b];
                const bool sizesMeet = ra.minSize.width <= rb.maxSize.width
                    && rb.minSize.width <= ra.maxSize.width
                    && ra.minSize.height <= rb.maxSize.height
                    && rb.minSize.height <= ra.maxSize.height;
                if ((ra.region & rb.region).empty() || !sizesMeet) {
                    continue;
                }
                unite(regions[a], regions[b]);
                regions.erase(regions.begin() + long(b));
                merged = true;
            }
        }
    }
}

std::vector<CascadeDetection> CascadeKind::scan(const cv::Mat& grey, const cv::Rect& region,
    cv::Size minSize, cv::Size maxSize, const SearchOptions& search)
{
    const cv::Rect whole(0, 0, grey.cols, grey.rows);
    const cv::Rect roi = region & whole;
    std::vector<CascadeDetection> out(size_t(m_bank.size()));
    if (roi.empty()) {
        return out;
    }
    // Windows past the frame's edges where a region touches them.
    auto edgePad = [&](const cv::Rect& r) {
        EdgePad pad;
        pad.reach = search.edgeReach;
        pad.left = r.x == 0;
        pad.top = r.y == 0;
        pad.right = r.br().x == whole.br().x;
        pad.bottom = r.br().y == whole.br().y;
        return pad;
    };
    // Raw hits of cascade i over region r, in frame pixels, appended to its result.
    auto appendHits = [&](int i, const cv::Rect& r, const std::vector<cv::Rect>& hits) {
        std::vector<cv::Rect>& into = out[size_t(i)].rawHits;
        for (const cv::Rect& h : hits) {
            into.push_back(h + r.tl());
        }
    };
    auto scanRegion = [&](int i, const cv::Rect& r, cv::Size lo, cv::Size hi) {
        std::vector<cv::Rect> hits;
        const cv::Mat view = grey(r);
        if (const StumpCascade* own = search.ownEvaluator ? m_bank.ownEvaluator(i) : nullptr) {
            hits = own->detectRaw(view, search.scaleFactor, lo, hi, edgePad(r));
        } else {
            m_bank.classifier(i).detectMultiScale(view, hits, search.scaleFactor, 0, 0, lo, hi);
        }
        appendHits(i, r, hits);
    };
    auto finish = [&](int i) {
        CascadeDetection& result = out[size_t(i)];
        // OpenCV collects hits from parallel strips; sort them so every run reads the same.
        std::sort(result.rawHits.begin(), result.rawHits.end(), rectLess);
        const NeighbourGroup group = groupNeighbours(result.rawHits, search.groupEps);
        result.neighbours = group.neighbours;
        result.representative = group.representative;
    };
    auto inParallel = [&](const std::vector<int>& cascades, const auto& work) {
        if (search.concurrent && cascades.size() > 1) {
            std::vector<std::future<void>> pending;
            pending.reserve(cascades.size() - 1);
            for (size_t k = 1; k < cascades.size(); ++k) {
                pending.push_back(std::async(std::launch::async, work, cascades[k]));
            }
            work(cascades.front());
            for (auto& f : pending) {
                f.get();
            }
        } else {
            for (const int i : cascades) {
                work(i);
            }
        }
    };

    const int gate = search.gatedBank ? gateIndex() : -1;
    std::vector<int> others;
    for (int i = 0; i < m_bank.size(); ++i) {
        if (i != gate) {
            others.push_back(i);
        }
    }
    if (gate < 0) {
        inParallel(others, [&](int i) {
            scanRegion(i, roi, minSize, maxSize);
            finish(i);
        });
        return out;
    }
    // The gate alone over the region (its evaluator uses both cores), then the others only
    // around its raw hits, within the caller's region and size limits.
    scanRegion(gate, roi, minSize, maxSize);
    finish(gate);
    const std::vector<GateRegion> regions = gateRegions(out[size_t(gate)].rawHits, roi, search);
    // One pyramid per region for all the others when Tandem's evaluator runs them all with one
    // window size and feature type: the same resized images and integrals, built once instead
    // of once each.
    const StumpCascade* builder = nullptr;
    bool tilted = false;
    bool shared = search.ownEvaluator && search.sharedPyramid;
    for (const int i : others) {
        const StumpCascade* own = shared ? m_bank.ownEvaluator(i) : nullptr;
        if (!own
            || (builder
                && (own->windowSize() != builder->windowSize()
                    || own->readsSquares() != builder->readsSquares()))) {
            shared = false;
            break;
        }
        builder = builder ? builder : own;
        tilted = tilted || own->needsTilted();
    }
    for (const GateRegion& g : regions) {
        cv::Size lo(
            std::max(g.minSize.width, minSize.width), std::max(g.minSize.height, minSize.height));
        cv::Size hi = g.maxSize;
        if (maxSize.area() > 0) {
            hi = cv::Size(std::min(hi.width, maxSize.width), std::min(hi.height, maxSize.height));
        }
        if (hi.width < lo.width || hi.height < lo.height) {
            continue;
        }
        if (!shared) {
            inParallel(others, [&](int i) { scanRegion(i, g.region, lo, hi); });
            continue;
        }
        builder->buildPyramid(
            grey(g.region), search.scaleFactor, lo, hi, edgePad(g.region), tilted, m_pyramid);
        inParallel(others, [&](int i) {
            std::vector<cv::Rect> hits;
            for (const StumpCascade::RawWindow& w :
                m_bank.ownEvaluator(i)->scanPyramid(m_pyramid)) {
                hits.push_back(w.rect);
            }
            appendHits(i, g.region, hits);
        });
    }
    for (const int i : others) {
        finish(i);
    }
    return out;
}

} // namespace tandem
