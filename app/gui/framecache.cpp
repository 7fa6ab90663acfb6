#include "framecache.h"

#include <algorithm>

#include <QApplication>
#include <QImageReader>
#include <QPointer>
#include <QThreadPool>

namespace tandem {

namespace {

constexpr int kParallelReads = 2;

} // namespace

FrameCache::FrameCache(QObject* parent)
    : QObject(parent)
{ }

FrameCache::~FrameCache() = default; // reads under way find the cache gone and drop the frame

void FrameCache::setFrames(int count, std::function<QString(int)> pathOf)
{
    ++m_generation;
    m_count = count;
    m_pathOf = std::move(pathOf);
    m_cache.clear();
    m_recent.clear();
    m_queue.clear();
    m_reading.clear();
    m_reads = 0;
}

void FrameCache::touch(int index)
{
    m_recent.remove(index);
    m_recent.push_front(index);
    while (int(m_recent.size()) > kCapacity) {
        m_cache.erase(m_recent.back());
        m_recent.pop_back();
    }
}

QImage FrameCache::image(int index)
{
    if (index < 0 || index >= m_count) {
        return {};
    }
    // This frame first, then the ones ahead, then the one behind; queued reads of frames
    // far from here are no longer wanted.
    m_queue.erase(std::remove_if(m_queue.begin(), m_queue.end(),
                      [&](int i) { return i < index - 1 || i > index + kAhead; }),
        m_queue.end());
    for (int i = index - 1; i <= index + kAhead; ++i) {
        want(i);
    }
    auto it = std::find(m_queue.begin(), m_queue.end(), index);
    if (it != m_queue.end()) {
        m_queue.erase(it);
        m_queue.push_front(index);
    }
    QImage found;
    if (auto c = m_cache.find(index); c != m_cache.end()) {
        found = c->second;
        touch(index);
    }
    startReads();
    return found;
}

void FrameCache::want(int index)
{
    if (index < 0 || index >= m_count || m_cache.count(index) || m_reading.count(index)
        || std::find(m_queue.begin(), m_queue.end(), index) != m_queue.end()) {
        return;
    }
    m_queue.push_back(index);
}

void FrameCache::startReads()
{
    while (int(m_reading.size()) < kParallelReads && !m_queue.empty()) {
        const int index = m_queue.front();
        m_queue.pop_front();
        m_reading.insert(index);
        const QString path = m_pathOf(index);
        const unsigned generation = m_generation;
        QPointer<FrameCache> self(this);
        m_pool.setMaxThreadCount(kParallelReads);
        m_pool.start([self, generation, index, path] {
            QImageReader reader(path);
            QImage image = reader.read();
            const QString error = image.isNull()
                ? tr("%1: cannot be read (%2)").arg(path, reader.errorString())
                : QString();
            QMetaObject::invokeMethod(
                qApp,
                [self, generation, index, image, error] {
                    if (self) {
                        self->finished(generation, index, image, error);
                    }
                },
                Qt::QueuedConnection);
        });
    }
}

void FrameCache::finished(unsigned generation, int index, const QImage& image, const QString& error)
{
    if (generation != m_generation) {
        return; // another dataset since
    }
    m_reading.erase(index);
    ++m_reads;
    if (error.isEmpty()) {
        m_cache[index] = image;
        touch(index);
        Q_EMIT loaded(index, image);
    } else {
        Q_EMIT failed(index, error);
    }
    startReads();
}

} // namespace tandem
